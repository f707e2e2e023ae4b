"""The scene canvas every stage draws on by default: A4 landscape (297 x 210 mm) at 4 px per mm.

A leaf module (no imports), so the settings can name the default without loading a stage."""

PX_PER_MM = 4
WIDTH_PX = 297 * PX_PER_MM  # 1188
HEIGHT_PX = 210 * PX_PER_MM  # 840
