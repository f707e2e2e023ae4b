"""sketchbot: natural-language scene description -> composed scene -> line drawing -> robot program.

Implements the robotic drawing pipeline of the dissertation (chapter 4) on the discrete-event
control of chapter 2. Stages live in one package each and pass typed data forward only:
language -> layout -> scene (on des) -> motion. ``app.pipeline`` composes them.
"""

__version__ = "0.1.0"
