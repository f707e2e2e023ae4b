"""Import the curated embedded asset library into ``data/library/`` (issue 6).

Sources:

* OpenMoji 17.0.0 (CC BY-SA 4.0), from the npm registry: ``npm pack openmoji@17.0.0`` (run by this
  script into a temp dir when no ``--source`` is given) or ``--source DIR`` = the unpacked package
  (the folder holding ``black/svg``, ``color/svg`` and ``data/openmoji.csv``).
* Abstract Scenes clipart (CC BY-NC 4.0, via CoDraw) from ``--abstract-scenes DIR`` (default
  ``/work/shared/data/abstract-scenes/Pngs``) for objects OpenMoji lacks as a whole body (boy, girl,
  bear) or draws differently; their line art is derived here by edge extraction. Non-commercial only.
* Line art drawn for sketchbot (MIT, in this file): table, bench, sofa, lamp, fire hydrant, vase, microwave,
  oven, refrigerator, sink, surfboard, parking meter, snowboard, remote, toaster, hair drier; plate, pole, pan,
  shelf, bookshelf, fence, bush, tower, clock tower, tray, carriage, counter, cabinet, curtain, bridge, hay bale,
  cage, celery, toothpaste, wagon, traffic cone, sign, street light, pillow, net, pram, license plate, cutting
  board, urinal; ramp, salad, fireplace, hedge, branch, dock, silo, hurdle, tunnel (and second pictures: wall
  shelf, rail fence, table lamp; and of food, plants and things outside COCO, the NOTES of 'apple tree' list
  them); whole-body lion, fox, wolf and frog; a second picture for every COCO category
  that had one (the NOTES of 'bicycle' list them) and a third for many (the NOTES of 'cup' and 'horse'); a
  second picture for sixteen animals outside COCO and a third for two (the NOTES of 'tiger'); and the
  five context backgrounds; and second pictures of vehicles, buildings and fixtures that had one (the NOTES of
  'ambulance' list them). Seated people in profile (issue 12, the POSED table): OpenMoji's person, man and
  woman seated, and the Abstract Scenes boy and girl seated (also the child's), drawn in sketchbot's line style;
  and the same five lying on their backs (LYING); a cat and a dog lying on the belly, head up (LYING too).
* The OpenMoji boats lose their patch of water here (``BOAT_WATER``), so that a boat stands on its own.
* Seat lines (``SEAT``) and window rectangles (``WINDOWS``: the panes a passenger is seen through, issue 12)
  are measured by hand on the rendered pictures and written into the entries.

Every asset is chosen by hand (the CURATION table) after looking at a contact sheet
(``--contact-sheet out.png``); a label with no asset is simply absent and the scene reports it missing.

Usage: ``.venv/bin/python scripts/import_library.py [--source DIR] [--out data/library] [--contact-sheet PNG]``
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tarfile
import tempfile
from pathlib import Path

import cv2
import numpy as np
import resvg_py
from PIL import Image

OPENMOJI_VERSION = "17.0.0"
OPENMOJI_LICENCE = "CC BY-SA 4.0"
OPENMOJI_ATTRIBUTION = "OpenMoji - the open-source emoji and icon project (openmoji.org), License: CC BY-SA 4.0"
AS_LICENCE = "CC BY-NC 4.0"
AS_ATTRIBUTION = (
    "Abstract Scenes clipart, C. L. Zitnick and D. Parikh (2013), as distributed with CoDraw (Kim et al. 2019), "
    "License: CC BY-NC 4.0 (non-commercial use only)"
)
SKETCHBOT_LICENCE = "MIT"
SKETCHBOT_ATTRIBUTION = "Drawn for sketchbot, License: MIT"

ROOT = Path(__file__).resolve().parent.parent
SHARED_DIR = Path(os.environ.get("SKETCHBOT_SHARED_DIR", ROOT.parent / "shared"))
DEFAULT_AS_DIR = SHARED_DIR / "data" / "abstract-scenes" / "Pngs"

# label -> (synonyms, tags, candidates). A candidate is "om:HEX" (OpenMoji hexcode), "as:FILE" (Abstract
# Scenes png stem) or "sb:NAME" (drawn below). The first candidate is the default picture; change_img walks
# the others. Notes record where a picture is a stand-in that still shows the object.
CURATION: dict[str, tuple[list[str], list[str], list[str]]] = {
    # --- PASCAL VOC classes ---
    "airplane": (["aeroplane", "plane", "jet", "aircraft", "airliner"], ["vehicle", "sky"],
                 ["om:2708", "om:1F6E9", "as:s_7s"]),
    "bicycle": (["bike", "cycle"], ["vehicle", "road"], ["om:1F6B2", "sb:bicycle", "sb:bmx bike"]),
    "bird": (["birdie", "pigeon", "dove", "sparrow"], ["animal", "sky"], ["om:1F426", "om:1F54A", "om:E009"]),
    "boat": (["sailboat", "yacht", "speedboat", "canoe", "motorboat", "dinghy"], ["vehicle", "sea"],
             ["om:26F5", "om:1F6A4", "om:1F6E5", "om:1F6F6"]),
    "ship": (["steamer", "liner", "ferry"], ["vehicle", "sea"], ["om:1F6A2", "om:1F6F3", "sb:container ship"]),
    "bottle": (["flask"], ["drink", "kitchen"], ["om:E0CB", "om:E0CC", "as:e_3s"]),
    "bus": (["coach", "minibus", "omnibus"], ["vehicle", "road"], ["om:1F68C", "om:1F690", "om:1F68D"]),
    "car": (["automobile", "sedan", "auto", "motorcar", "station wagon"], ["vehicle", "road"],
            ["om:1F697", "om:1F699", "om:1F3CE"]),
    "taxi": (["cab", "taxicab"], ["vehicle", "road", "car"], ["om:1F695", "om:1F696", "sb:black cab"]),
    "police car": (["patrol car", "cop car"], ["vehicle", "road", "car"], ["om:1F693", "om:1F694", "sb:patrol car"]),
    "cat": (["kitten", "kitty", "feline", "tomcat"], ["animal", "pet"], ["om:1F408", "om:1F408-200D-2B1B", "as:a_1s"]),
    "chair": (["seat", "stool"], ["furniture", "indoor"], ["om:1FA91", "om:E141", "sb:kitchen chair"]),
    "cow": (["calf", "bull", "ox", "cattle", "heifer"], ["animal", "farm"],
            ["om:1F404", "om:1F402", "sb:holstein cow"]),
    "table": (["dining table", "diningtable", "desk", "kitchen table", "picnic table"], ["furniture", "indoor"],
              ["sb:table", "as:p_6s", "sb:round table"]),
    "dog": (["puppy", "doggy", "doggie", "hound", "pup", "pooch"], ["animal", "pet"],
            ["om:1F415", "om:1F429", "as:a_2s", "om:1F9AE"]),
    "horse": (["pony", "stallion", "mare", "foal"], ["animal", "farm"], ["om:1F40E", "sb:horse", "sb:grazing horse"]),
    "motorcycle": (["motorbike", "motor bike", "motor cycle"], ["vehicle", "road"],
                   ["om:1F3CD", "sb:motorcycle", "sb:dirt bike"]),
    "person": (["human", "pedestrian", "someone", "people", "adult"], ["people"], ["om:1F9CD", "om:1F6B6", "om:1F3C3"]),
    "man": (["guy", "gentleman", "father", "dad", "husband"], ["people", "person"],
            ["om:1F9CD-200D-2642-FE0F", "om:1F6B6-200D-2642-FE0F", "om:1F3C3-200D-2642-FE0F"]),
    "woman": (["lady", "mother", "mom", "wife"], ["people", "person"],
              ["om:1F9CD-200D-2640-FE0F", "om:1F6B6-200D-2640-FE0F", "om:1F3C3-200D-2640-FE0F"]),
    "boy": (["son", "lad"], ["people", "person", "child"], ["as:hb0_0s", "as:hb0_5s", "sb:boy in a hoodie"]),
    "girl": (["daughter", "lass"], ["people", "person", "child"],
             ["as:hb1_0s", "as:hb1_5s", "sb:girl in a purple dress"]),
    "child": (["kid", "toddler", "youngster"], ["people", "person"],
              ["as:hb0_11s", "as:hb1_11s", "sb:child in a raincoat"]),
    "potted plant": (["houseplant", "pot plant", "plant pot", "pottedplant", "plant"], ["plant", "indoor"],
                     ["om:1FAB4", "sb:potted plant", "sb:flower pot"]),
    "sheep": (["lamb", "ewe", "ram"], ["animal", "farm"], ["om:1F411", "om:1F40F", "sb:woolly sheep"]),
    "sofa": (["couch", "settee", "loveseat", "divan"], ["furniture", "indoor"],
             ["sb:sofa", "om:1F6CB", "sb:chesterfield sofa"]),
    "train": (["locomotive", "railway", "engine", "railroad"], ["vehicle"], ["om:1F686", "om:1F682", "om:1F684"]),
    "tv": (["television", "tv monitor", "tvmonitor", "telly"], ["indoor", "electronics"],
           ["om:1F4FA", "sb:old tv", "sb:flat tv"]),
    "computer": (["monitor", "desktop", "pc", "screen"], ["indoor", "electronics"],
                 ["om:1F5A5", "sb:desktop pc", "sb:retro computer"]),
    # --- Abstract Scenes kinds ---
    "sun": (["sunshine"], ["sky"], ["om:2600", "as:s_3s", "sb:summer sun"]),
    "cloud": (["clouds"], ["sky"], ["om:2601", "as:s_2s", "as:s_5s"]),
    "moon": (["crescent", "full moon"], ["sky"], ["om:1F319", "om:1F315", "om:1F31B"]),
    "star": ([], ["sky"], ["om:2B50", "om:1F31F", "sb:twinkling star"]),
    "rainbow": ([], ["sky"], ["om:1F308", "sb:rainbow arch", "sb:rainbow between clouds"]),
    "tree": (["oak", "pine", "fir"], ["plant", "park"], ["om:1F333", "om:1F332", "as:p_8s", "as:p_7s"]),
    "apple tree": (["fruit tree"], ["plant", "park"], ["as:p_9s", "sb:apple tree", "sb:apple harvest tree"]),
    "palm tree": (["palm"], ["plant", "beach"], ["om:1F334", "sb:palm tree", "sb:leaning palm tree"]),
    "ball": (["soccer ball", "soccerball", "football ball", "beach ball"], ["toy", "sport"],
             ["om:26BD", "as:t_2s", "as:t_4s"]),
    "basketball": ([], ["toy", "sport", "ball"], ["om:1F3C0", "as:t_3s", "sb:turned basketball"]),
    "baseball": ([], ["toy", "sport", "ball"], ["om:26BE", "as:t_0s", "sb:turned baseball"]),
    "football": (["american football", "rugby ball"], ["toy", "sport", "ball"], ["om:1F3C8", "as:t_6s", "om:1F3C9"]),
    "tennis racket": (["racket", "racquet"], ["sport"], ["as:t_12s", "sb:tennis racket", "sb:blue tennis racket"]),
    "baseball bat": (["bat"], ["sport"], ["as:t_8s", "sb:baseball bat", "sb:aluminium bat"]),
    "baseball glove": (["glove", "mitt"], ["sport"], ["as:t_10s", "sb:baseball mitt", "sb:catcher mitt"]),
    "frisbee": (["flying disc"], ["toy", "sport"], ["om:1F94F", "as:t_7s", "sb:flying frisbee"]),
    "kite": ([], ["toy", "sky"], ["om:1FA81", "as:t_13s", "sb:diamond kite"]),
    "balloon": (["balloons"], ["toy", "party"], ["om:1F388", "as:t_9s", "sb:heart balloon"]),
    "hot air balloon": ([], ["sky", "vehicle"], ["as:s_1s", "sb:striped balloon", "sb:banded balloon"]),
    "helicopter": (["chopper"], ["vehicle", "sky"], ["om:1F681", "as:s_0s", "sb:rescue helicopter"]),
    "rocket": (["spaceship"], ["vehicle", "sky"], ["om:1F680", "as:s_6s", "sb:space rocket"]),
    "hat": (["cap", "top hat", "bonnet"], ["clothing"], ["om:1F452", "om:1F3A9", "om:1F9E2", "as:c_0s"]),
    "crown": ([], ["clothing"], ["om:1F451", "as:c_1s", "sb:imperial crown"]),
    "glasses": (["eyeglasses", "spectacles"], ["clothing"], ["om:1F453", "as:c_8s", "sb:round glasses"]),
    "sunglasses": (["shades"], ["clothing"], ["om:1F576", "as:c_9s", "sb:aviator sunglasses"]),
    "pizza": ([], ["food"], ["om:1F355", "as:e_1s", "sb:pizza slice"]),
    "hot dog": (["hotdog", "frankfurter", "sausage"], ["food"], ["om:1F32D", "as:e_2s", "sb:mustard hot dog"]),
    "hamburger": (["burger", "cheeseburger"], ["food"], ["om:1F354", "as:e_5s", "sb:double cheeseburger"]),
    "pie": (["tart"], ["food"], ["om:1F967", "as:e_0s", "sb:slice of cherry pie"]),
    "drink": (["soda", "juice", "soft drink", "beverage"], ["food", "drink"], ["om:1F964", "as:e_6s", "sb:soda can"]),
    "apple": ([], ["food", "fruit"], ["om:1F34E", "om:1F34F", "sb:halved apple"]),
    "bear": (["grizzly"], ["animal"], ["as:a_0s", "om:1F43B-200D-2744-FE0F", "sb:walking bear"]),
    "teddy bear": (["teddy", "stuffed animal", "plush"], ["toy"],
                   ["om:1F9F8", "sb:sitting teddy bear", "sb:standing teddy bear"]),
    "snake": (["serpent"], ["animal"], ["om:1F40D", "as:a_5s", "sb:coiled cobra"]),
    "owl": ([], ["animal", "bird"], ["om:1F989", "as:a_4s", "sb:barn owl"]),
    "duck": (["duckling"], ["animal", "bird"], ["om:1F986", "as:a_3s", "sb:resting duck"]),
    "slide": (["playground slide"], ["park", "playground"], ["om:1F6DD", "as:p_1s", "sb:wavy slide"]),
    "swing": (["swings", "swing set"], ["park", "playground"], ["as:p_4s", "sb:swing set", "sb:tyre swing"]),
    "sandbox": (["sandpit"], ["park", "playground"], ["as:p_2s", "sb:wooden sandbox", "sb:tyre sandbox"]),
    "grill": (["barbecue", "bbq"], ["park"], ["as:p_3s", "sb:trolley barbecue", "sb:gas grill"]),
    "tent": (["camping tent"], ["park", "camping"], ["om:26FA", "as:p_5s", "sb:dome tent"]),
    "fire": (["campfire", "bonfire", "flame"], ["camping"], ["om:1F525", "as:t_14s", "sb:fire pit"]),
    "shovel": (["spade"], ["tool", "toy"], ["om:1FA8F", "as:t_11s", "sb:snow shovel"]),
    "bucket": (["pail"], ["toy"], ["om:1FAA3", "as:t_1s", "sb:wooden bucket"]),
    # --- COCO scene objects ---
    "bed": (["cot"], ["furniture", "indoor"], ["om:1F6CF", "sb:bed", "sb:bunk bed"]),
    "lamp": (["floor lamp", "standard lamp", "light", "table lamp", "desk lamp"], ["furniture", "indoor"],
             ["sb:lamp", "sb:table lamp", "sb:desk lamp"]),
    "bench": (["park bench"], ["furniture", "park"], ["sb:bench", "sb:garden bench", "sb:green park bench"]),
    "toilet": (["loo", "lavatory"], ["indoor", "bathroom"], ["om:1F6BD", "sb:toilet", "sb:front toilet"]),
    "bathtub": (["bath", "tub"], ["indoor", "bathroom"],
                ["om:1F6C1", "sb:clawfoot bathtub", "sb:foam bathtub"]),
    "door": (["doorway"], ["indoor", "building"], ["om:1F6AA", "sb:panelled door", "sb:open door"]),
    "window": ([], ["indoor", "building"], ["om:1FA9F", "sb:sash window", "sb:shuttered window"]),
    "mirror": ([], ["indoor"], ["om:1FA9E", "sb:cheval mirror", "sb:round wall mirror"]),
    "picture": (["painting", "picture frame", "frame"], ["indoor"],
                ["om:E142", "sb:framed landscape", "sb:framed portrait"]),
    "clock": (["alarm clock", "wall clock"], ["indoor"], ["om:1F570", "om:23F0", "om:1F552"]),
    "candle": ([], ["indoor"], ["om:1F56F", "sb:candlestick", "sb:pillar candle"]),
    "washing machine": (["washer"], ["indoor", "appliance"],
                        ["om:E1CF", "sb:front-loading washer", "sb:top-loading washer"]),
    "elephant": ([], ["animal", "zoo"], ["om:1F418", "sb:elephant", "sb:trumpeting elephant"]),
    "giraffe": ([], ["animal", "zoo"], ["om:1F992", "sb:giraffe", "sb:walking giraffe"]),
    "zebra": ([], ["animal", "zoo"], ["om:1F993", "sb:zebra", "sb:grazing zebra"]),
    "tiger": ([], ["animal", "zoo"], ["om:1F405", "sb:sitting tiger", "sb:lying tiger"]),
    "monkey": (["ape", "chimp"], ["animal", "zoo"], ["om:1F412", "sb:sitting monkey", "om:1F9A7"]),
    "camel": (["dromedary", "bactrian camel"], ["animal", "zoo"], ["om:1F42A", "om:1F42B", "sb:kneeling camel"]),
    "kangaroo": ([], ["animal", "zoo"], ["om:1F998", "sb:hopping kangaroo", "sb:kangaroo with a joey"]),
    "deer": (["stag", "doe"], ["animal"], ["om:1F98C", "om:E003", "sb:spotted fawn"]),
    "goat": (["kid goat"], ["animal", "farm"], ["om:1F410", "sb:goat", "sb:lying goat"]),
    "pig": (["hog", "piglet", "swine"], ["animal", "farm"], ["om:1F416", "sb:pig", "sb:pig from the front"]),
    "chicken": (["hen", "rooster", "cock"], ["animal", "farm", "bird"], ["om:1F413", "sb:hen", "sb:pecking hen"]),
    "mouse": (["mice"], ["animal"], ["om:1F401", "sb:mouse", "sb:sitting mouse"]),
    "rabbit": (["bunny", "hare"], ["animal", "pet"], ["om:1F407", "sb:rabbit", "sb:front rabbit"]),
    "penguin": ([], ["animal", "bird"], ["om:1F427", "sb:penguin", "sb:emperor penguin"]),
    "turtle": (["tortoise", "terrapin"], ["animal"], ["om:1F422", "sb:sea turtle", "sb:turtle from above"]),
    "fish": (["goldfish"], ["animal", "sea"], ["om:1F41F", "om:1F420", "om:E000"]),
    "whale": ([], ["animal", "sea"], ["om:1F40B", "om:1F433", "om:1FACD"]),
    "dolphin": ([], ["animal", "sea"], ["om:1F42C", "sb:swimming dolphin", "sb:upright dolphin"]),
    "shark": ([], ["animal", "sea"], ["om:1F988", "sb:shark", "sb:hammerhead shark"]),
    "crab": ([], ["animal", "sea"], ["om:1F980", "sb:blue crab", "sb:hermit crab"]),
    "octopus": ([], ["animal", "sea"], ["om:1F419", "sb:swimming octopus", "sb:jetting octopus"]),
    "butterfly": ([], ["animal", "insect"], ["om:1F98B", "sb:spread butterfly", "sb:butterfly with folded wings"]),
    "bee": (["honeybee", "bumblebee"], ["animal", "insect"], ["om:1F41D", "sb:bee", "sb:bee from above"]),
    "snail": ([], ["animal"], ["om:1F40C", "sb:garden snail", "sb:pond snail"]),
    "truck": (["lorry", "van", "pickup"], ["vehicle", "road"], ["om:1F69A", "om:1F6FB", "om:1F69B"]),
    "tractor": ([], ["vehicle", "farm"], ["om:1F69C", "sb:loader tractor", "sb:blue tractor"]),
    "ambulance": ([], ["vehicle", "road"], ["om:1F691", "sb:box ambulance", "sb:battenburg ambulance"]),
    "fire engine": (["fire truck", "firetruck"], ["vehicle", "road"],
                    ["om:1F692", "sb:ladder fire engine", "sb:vintage fire engine"]),
    "tram": (["streetcar", "trolley"], ["vehicle", "road"], ["om:1F68A", "om:1F68B", "sb:heritage tram"]),
    "scooter": (["kick scooter", "motor scooter", "moped", "vespa"], ["vehicle", "road"],
                ["om:1F6F4", "om:1F6F5", "sb:vespa scooter"]),
    "skateboard": (["skate board"], ["sport", "toy"], ["om:1F6F9", "sb:red skateboard", "sb:longboard from above"]),
    "skis": (["ski"], ["sport"], ["om:1F3BF", "sb:skis", "sb:skis lying flat"]),
    "traffic light": (["traffic signal", "stoplight"], ["road"],
                      ["om:1F6A6", "om:1F6A5", "sb:traffic light with visors"]),
    "stop sign": ([], ["road"], ["om:1F6D1", "sb:stop sign", "sb:slanted stop sign"]),
    "fountain": ([], ["city"], ["om:26F2", "sb:tiered fountain", "sb:jet fountain"]),
    "flower": (["tulip", "rose", "sunflower", "daisy", "blossom"], ["plant"],
               ["om:1F337", "om:1F33B", "om:1F339", "om:1F33C"]),
    "cactus": ([], ["plant"], ["om:1F335", "sb:potted cactus", "sb:prickly pear cactus"]),
    "mushroom": (["toadstool"], ["plant"], ["om:1F344", "om:E0C8", "sb:parasol mushroom"]),
    "house": (["home", "cottage"], ["building"], ["om:1F3E0", "om:1F3E1", "sb:two-storey house"]),
    "castle": (["palace", "fortress"], ["building"], ["om:1F3F0", "om:1F3EF", "sb:fairy-tale castle"]),
    "building": (["office building", "office", "skyscraper"], ["building", "city"],
                 ["om:1F3E2", "om:1F3EC", "om:1F3DB"]),
    "school": ([], ["building"], ["om:1F3EB", "sb:schoolhouse", "sb:brick school"]),
    "hospital": ([], ["building"], ["om:1F3E5", "sb:hospital with wings", "sb:glass hospital"]),
    "mountain": (["hill"], ["landscape"], ["om:26F0", "om:1F3D4", "om:1F5FB"]),
    "rock": (["stone", "boulder"], ["landscape"], ["om:1FAA8", "sb:boulders", "sb:flat rock"]),
    "snowman": ([], ["winter"], ["om:2603", "om:26C4", "sb:snowman with a scarf"]),
    "umbrella": (["parasol"], ["clothing"], ["om:2602", "om:26F1", "om:1F302"]),
    "backpack": (["rucksack", "schoolbag", "knapsack"], ["clothing", "bag"],
                 ["om:1F392", "sb:backpack", "sb:hiking rucksack"]),
    "handbag": (["purse", "bag"], ["clothing", "bag"], ["om:1F45C", "om:1F45D", "om:1F45B"]),
    "suitcase": (["luggage"], ["bag"], ["om:1F9F3", "sb:trolley suitcase", "sb:blue suitcase"]),
    "tie": (["necktie"], ["clothing"], ["om:1F454", "sb:striped tie", "sb:bow tie"]),
    "cake": (["birthday cake"], ["food"], ["om:1F382", "om:E0C7", "om:1F370"]),
    "banana": ([], ["food", "fruit"], ["om:1F34C", "sb:bananas", "sb:half-peeled banana"]),
    "orange": (["tangerine"], ["food", "fruit"], ["om:1F34A", "om:E0C0", "sb:orange wedge"]),
    "pear": ([], ["food", "fruit"], ["om:1F350", "sb:pear", "sb:halved pear"]),
    "grapes": (["grape"], ["food", "fruit"], ["om:1F347", "sb:bunch of grapes", "sb:green grapes"]),
    "strawberry": ([], ["food", "fruit"], ["om:1F353", "sb:strawberry", "sb:halved strawberry"]),
    "watermelon": ([], ["food", "fruit"], ["om:1F349", "sb:whole watermelon", "sb:half watermelon"]),
    "broccoli": ([], ["food", "vegetable"], ["om:1F966", "sb:broccoli", "sb:broccoli spear"]),
    "carrot": ([], ["food", "vegetable"], ["om:1F955", "sb:carrot", "sb:bunch of carrots"]),
    "sandwich": ([], ["food"], ["om:1F96A", "sb:club sandwich", "sb:sub sandwich"]),
    "donut": (["doughnut"], ["food"], ["om:1F369", "sb:iced donut", "sb:chocolate donut"]),
    "bread": (["loaf", "baguette"], ["food"], ["om:1F35E", "om:1F956", "om:E0CA"]),
    "ice cream": (["icecream", "ice cream cone", "sundae"], ["food"], ["om:1F368", "om:1F366", "sb:two-scoop cone"]),
    "cup": (["mug", "coffee", "teacup"], ["kitchen", "drink"], ["om:2615", "om:1F375", "sb:paper coffee cup"]),
    "wine glass": (["glass", "wineglass"], ["kitchen", "drink"],
                   ["om:1F377", "sb:wine glass", "sb:glass of white wine"]),
    "teapot": ([], ["kitchen"], ["om:1FAD6", "sb:blue teapot", "sb:brass moroccan teapot"]),
    "bowl": ([], ["kitchen"], ["om:1F963", "sb:bowl", "om:1F35C"]),
    "spoon": ([], ["kitchen"], ["om:1F944", "sb:teaspoon", "sb:wooden spoon"]),
    "fork": (["cutlery"], ["kitchen"], ["om:1F374", "sb:fork", "sb:wooden fork"]),
    "knife": (["kitchen knife"], ["kitchen", "tool"], ["om:1F52A", "sb:table knife", "sb:kitchen knife"]),
    "scissors": ([], ["tool", "office"], ["om:2702", "sb:scissors", "sb:closed scissors"]),
    "laptop": (["notebook computer"], ["electronics"], ["om:1F4BB", "sb:laptop", "sb:angled laptop"]),
    "keyboard": ([], ["electronics"], ["om:2328", "om:E1D1", "sb:black keyboard"]),
    "cell phone": (["phone", "mobile phone", "smartphone", "cellphone", "mobile", "iphone"], ["electronics"],
                   ["om:1F4F1", "sb:flip phone", "sb:smartphone with apps"]),
    "camera": ([], ["electronics"], ["om:1F4F7", "om:1F4F8", "sb:instant camera"]),
    "radio": ([], ["electronics"], ["om:1F4FB", "sb:retro radio", "sb:cathedral radio"]),
    "guitar": ([], ["music"], ["om:1F3B8", "sb:acoustic guitar", "sb:upright classical guitar"]),
    "book": (["books", "novel"], ["indoor"], ["om:1F4D5", "om:1F4D6", "om:1F4DA"]),
    "basket": ([], ["indoor"], ["om:1F9FA", "sb:picnic basket", "sb:laundry basket"]),
    "ladder": ([], ["tool"], ["om:1FA9C", "sb:step ladder", "sb:extension ladder"]),
    "broom": ([], ["tool"], ["om:1F9F9", "sb:push broom", "sb:angle broom"]),
    "wheelbarrow": ([], ["tool", "garden"], ["om:E344", "sb:blue wheelbarrow", "sb:wooden wheelbarrow"]),
    "lawn mower": (["mower"], ["tool", "garden"], ["om:E343", "sb:ride-on mower", "sb:reel mower"]),
    "shopping cart": (["trolley cart", "cart"], ["city"], ["om:1F6D2", "sb:shopping trolley", "sb:full shopping cart"]),
    "wheelchair": ([], ["vehicle"], ["om:1F9BD", "om:E327", "sb:wheelchair from the front"]),
    # --- drawn for sketchbot: COCO objects OpenMoji has no whole picture of ---
    "fire hydrant": (["hydrant", "fireplug", "fire plug", "water hydrant"], ["road", "city", "street"],
                     ["sb:fire hydrant", "sb:yellow hydrant", "sb:silver hydrant"]),
    "vase": (["flower vase", "amphora"], ["indoor", "decoration"],
             ["sb:vase", "sb:vase of flowers", "sb:porcelain vase"]),
    "microwave": (["microwave oven"], ["kitchen", "appliance", "indoor"],
                  ["sb:microwave", "sb:white microwave", "sb:open microwave"]),
    "oven": (["stove", "cooker", "kitchen stove", "gas stove", "stovetop", "stove top"],
             ["kitchen", "appliance", "indoor"], ["sb:oven", "sb:gas stove", "sb:open oven"]),
    "refrigerator": (["fridge", "freezer", "icebox", "fridge freezer"], ["kitchen", "appliance", "indoor"],
                     ["sb:refrigerator", "sb:side-by-side fridge", "sb:retro fridge"]),
    "sink": (["washbasin", "wash basin", "basin", "washstand", "bathroom sink", "kitchen sink"],
             ["indoor", "bathroom", "kitchen"], ["sb:sink", "sb:kitchen sink", "sb:vanity sink"]),
    "surfboard": (["surf board", "surfing board"], ["sport", "beach", "sea"],
                  ["sb:surfboard", "sb:longboard", "sb:finned surfboard"]),
    "parking meter": (["parking metre", "pay station"], ["road", "city", "street"],
                      ["sb:parking meter", "sb:double parking meter", "sb:pay station"]),
    "snowboard": (["snow board"], ["sport", "snow"], ["sb:snowboard", "sb:upright snowboard", "sb:tilted snowboard"]),
    "remote": (["remote control", "tv remote", "clicker", "remote controller"], ["indoor", "electronics"],
               ["sb:remote", "sb:slim remote", "sb:flat remote"]),
    "toaster": (["bread toaster"], ["kitchen", "appliance", "indoor"],
                ["sb:toaster", "sb:chrome toaster", "sb:red toaster"]),
    "hair drier": (["hair dryer", "hairdryer", "hairdrier", "blow dryer", "blow drier", "blowdryer"],
                   ["bathroom", "indoor"], ["sb:hair drier", "sb:blue hair drier", "sb:pink hair drier"]),
    "toothbrush": (["tooth brush"], ["bathroom", "indoor"], ["om:1FAA5", "sb:toothbrush", "sb:electric toothbrush"]),
    # --- the "Scene fidelity" issue: nouns of COCO captions that had no picture, most frequent first ---
    "plate": (["platter", "saucer"], ["kitchen", "tableware"],
              ["sb:plate", "om:1F37D", "sb:blue-rimmed plate"]),
    "pole": (["post", "flagpole", "flag pole"], ["street", "city"],
             ["sb:pole", "sb:wooden pole", "sb:striped pole"]),
    "box": (["package", "parcel", "carton"], ["indoor", "container"], ["om:1F4E6", "sb:cardboard box", "sb:open box"]),
    "net": ([], ["sport"], ["sb:net", "om:1F945", "sb:fishing net"]),
    "pan": (["skillet", "frypan"], ["kitchen"], ["sb:pan", "om:1F373", "sb:saucepan"]),
    "shelf": (["shelving"], ["furniture", "indoor"],
              ["sb:shelf", "sb:wall shelf", "sb:cube shelf"]),
    "bookshelf": (["bookcase", "book shelf"], ["furniture", "indoor"],
                  ["sb:bookshelf", "sb:bookcase", "sb:cube bookshelf"]),
    "fence": (["fencing"], ["garden", "farm"],
              ["sb:fence", "sb:rail fence", "sb:iron railings"]),
    "bush": (["shrub", "shrubbery"], ["plant", "garden"], ["sb:bush", "sb:berry bush", "sb:potted topiary"]),
    "flag": (["pennant"], ["outdoor"], ["om:1F6A9", "om:1F3F3", "sb:striped flag"]),
    "shoe": (["sneaker"], ["clothing"], ["om:1F45F", "om:1F45E", "om:1F97F"]),
    "boot": ([], ["clothing"], ["om:1F97E", "om:1F462", "sb:wellington boot"]),
    "tower": (["watchtower", "turret"], ["building"], ["sb:tower", "om:1F5FC", "om:E205"]),
    "clock tower": (["clocktower", "big ben"], ["building", "city"],
                    ["sb:clock tower", "sb:spire clock tower", "sb:domed clock tower"]),
    "tray": ([], ["kitchen"], ["sb:tray", "sb:wooden tray", "sb:round tray"]),
    "onion": ([], ["food", "vegetable"], ["om:1F9C5", "sb:brown onion", "sb:halved red onion"]),
    "wave": ([], ["sea"], ["om:1F30A", "sb:breaking wave", "sb:barrel wave"]),
    "carriage": (["horse drawn carriage", "horse-drawn carriage", "stagecoach"],
                 ["vehicle", "road"], ["sb:carriage", "sb:open carriage", "sb:golden coach"]),
    "pram": (["baby carriage", "stroller", "pushchair", "baby buggy", "perambulator"],
             ["vehicle", "people"], ["sb:pram", "sb:folding pushchair", "sb:jogging stroller"]),
    "license plate": (["licence plate", "number plate", "registration plate"], ["vehicle", "road"],
                      ["sb:license plate", "sb:yellow license plate", "sb:square motorcycle plate"]),
    "cutting board": ([], ["kitchen"],
                      ["sb:cutting board", "sb:flat cutting board",
                       "sb:round cutting board"]),
    "urinal": ([], ["bathroom", "indoor"], ["sb:urinal", "sb:floor urinal", "sb:angled urinal"]),
    "pitcher": (["jug"], ["kitchen", "drink"], ["om:E153", "sb:water jug", "sb:clay pitcher"]),
    "counter": (["countertop", "worktop"], ["kitchen", "indoor"],
                ["sb:counter", "sb:counter with oven", "sb:bar counter"]),
    "paper": (["page", "document"], ["office"],
              ["om:1F4C4", "om:1F4C3", "sb:fanned papers"]),
    "newspaper": ([], ["office"], ["om:1F4F0", "om:1F5DE", "sb:open newspaper"]),
    "curtain": (["drapes", "drape", "drapery"], ["indoor"], ["sb:curtain", "sb:tied curtains", "sb:closed curtain"]),
    "shower": (["showerhead"], ["bathroom", "indoor"], ["om:1F6BF", "sb:shower cubicle", "sb:rain shower"]),
    "bridge": (["footbridge"], ["city", "landscape"], ["sb:bridge", "sb:arch bridge", "sb:humpback footbridge"]),
    "hay bale": (["hay", "bale", "haybale"], ["farm"], ["sb:hay bale", "sb:square hay bale", "sb:stack of hay bales"]),
    "cage": (["birdcage", "bird cage"], ["indoor", "animal"], ["sb:cage", "sb:pet cage", "sb:hamster cage"]),
    "egg": ([], ["food"], ["om:1F95A", "sb:egg in an egg cup", "sb:halved boiled egg"]),
    "celery": ([], ["food", "vegetable"], ["sb:celery", "sb:celery stalk", "sb:celery in a glass"]),
    "toothpaste": ([], ["bathroom"], ["sb:toothpaste", "sb:toothpaste tube", "sb:standing toothpaste tube"]),
    "cabinet": (["cupboard", "cabinetry"], ["furniture", "indoor"], ["sb:cabinet", "om:1F5C4", "sb:china cabinet"]),
    "wagon": ([], ["toy", "vehicle"], ["sb:wagon", "sb:wooden wagon", "sb:covered wagon"]),
    "church": (["chapel"], ["building"], ["om:26EA", "om:1F492", "sb:stone church"]),
    "traffic cone": (["safety cone"], ["road", "street"],
                     ["sb:traffic cone", "sb:fallen traffic cone", "sb:cone with a lamp"]),
    "sign": (["signboard", "signpost"], ["road", "street", "city"],
             ["sb:sign", "om:E094", "sb:warning sign"]),
    "street light": (["streetlight", "street lamp", "streetlamp", "lamp post", "lamppost"],
                     ["road", "street", "city"], ["sb:street light", "sb:lantern street light",
                                                      "sb:twin lamp post"]),
    "pillow": (["cushion"], ["indoor", "furniture"], ["sb:pillow", "sb:cushion", "sb:two pillows"]),
    "leaf": ([], ["plant"], ["om:1F341", "om:1F343", "sb:green oak leaf"]),
    "feather": (["quill"], ["bird"], ["om:1FAB6", "sb:blue feather", "sb:peacock feather"]),
    "parrot": (["macaw"], ["animal", "bird"], ["om:1F99C", "om:E010", "sb:cockatoo"]),
    "flamingo": ([], ["animal", "bird"], ["om:1F9A9", "sb:feeding flamingo", "sb:resting flamingo"]),
    "peacock": (["peafowl", "peahen"], ["animal", "bird"],
                ["om:1F99A", "sb:peacock in profile", "sb:peacock with fan"]),
    "goose": (["gander"], ["animal", "bird", "farm"], ["om:1FABF", "sb:canada goose", "sb:resting goose"]),
    "swan": ([], ["animal", "bird"], ["om:1F9A2", "sb:black swan", "sb:swan with raised wings"]),
    "lion": (["lioness"], ["animal", "zoo"], ["sb:lion", "om:1F981", "sb:lying lion"]),
    "frog": (["toad"], ["animal"], ["sb:frog", "om:1F438", "sb:frog on a lily pad"]),
    "fox": ([], ["animal"], ["sb:fox", "om:1F98A", "sb:sitting fox"]),
    "wolf": ([], ["animal"], ["sb:wolf", "om:1F43A", "sb:howling wolf"]),
    "baby": (["infant", "newborn"], ["people", "person"], ["sb:sitting baby", "om:1F476", "sb:crawling baby"]),
    "donkey": (["burro"], ["animal", "farm"], ["om:E001", "sb:donkey", "sb:braying donkey"]),
    "bin": (["trashcan", "wastebasket", "dustbin"], ["indoor", "street"],
            ["om:1F5D1", "sb:pedal bin", "sb:wheelie bin"]),
    "tennis ball": ([], ["sport", "ball"], ["om:1F3BE", "sb:tennis ball seam", "sb:tennis ball turned"]),
    "rhinoceros": (["rhino"], ["animal", "zoo"], ["om:1F98F", "sb:white rhino", "sb:trotting rhino"]),
    "hippopotamus": (["hippo"], ["animal", "zoo"], ["om:1F99B", "sb:yawning hippo", "sb:hippo from the front"]),
    "leopard": ([], ["animal", "zoo"], ["om:1F406", "sb:lying leopard", "sb:sitting leopard"]),
    "fire extinguisher": (["extinguisher"], ["indoor"],
                          ["om:1F9EF", "sb:extinguisher with hose", "sb:wheeled fire extinguisher"]),
    "bouquet": ([], ["plant", "decoration"], ["om:1F490", "sb:wrapped bouquet", "sb:bouquet of sunflowers"]),
    "cookie": (["biscuit"], ["food"], ["om:1F36A", "sb:chocolate chip cookie", "sb:sandwich cookie"]),
    "beer": (["beer mug", "tankard"], ["drink"], ["om:1F37A", "sb:pint of beer", "sb:bottle of beer"]),
    "pancake": (["hotcake", "flapjack"], ["food"], ["om:1F95E", "sb:pancake stack", "sb:tossed pancake"]),
    "mango": ([], ["food", "fruit"], ["om:1F96D", "sb:cubed mango", "sb:halved mango"]),
    "chocolate": ([], ["food"], ["om:1F36B", "sb:chocolate bar", "sb:heart box of chocolates"]),
    "spaghetti": (["pasta"], ["food"], ["om:1F35D", "sb:plate of spaghetti", "sb:nest of spaghetti"]),
    "microphone": (["mic"], ["music", "electronics"], ["om:1F3A4", "om:1F399", "sb:vintage microphone"]),
    "toilet paper": ([], ["bathroom"], ["om:1F9FB", "sb:toilet roll", "sb:roll on a holder"]),
    "seal": (["sea lion"], ["animal", "sea"], ["om:1F9AD", "sb:sea lion", "sb:seal pup"]),
    "log": (["firewood"], ["camping", "landscape"], ["om:1FAB5", "sb:log pile", "sb:fallen log"]),
    "helmet": ([], ["clothing", "sport"], ["om:E14A", "om:1FA96", "sb:bicycle helmet"]),
    "grasshopper": (["locust"], ["animal", "insect"], ["om:1F997", "sb:brown locust", "sb:grasshopper from above"]),
    "tablet": (["ipad"], ["electronics"], ["om:E1CC", "sb:upright tablet", "sb:landscape tablet"]),
    "briefcase": ([], ["bag", "office"], ["om:1F4BC", "sb:leather briefcase", "sb:leather satchel briefcase"]),
    "hotel": ([], ["building", "city"], ["om:1F3E8", "sb:hotel tower", "sb:seaside hotel"]),
    # --- second round: nouns of COCO captions still without a picture, most frequent first ---
    "rope": ([], ["tool"], ["om:1FAA2", "sb:coil of rope", "sb:skipping rope"]),
    "salad": ([], ["food", "vegetable"], ["sb:salad", "sb:salad on a plate", "sb:salad in a wooden bowl"]),
    "ramp": ([], ["sport", "park"], ["sb:ramp", "sb:kicker ramp", "sb:half pipe"]),
    "french fries": (["fries", "fry"], ["food"], ["om:1F35F", "sb:carton of fries", "sb:basket of fries"]),
    "fireplace": (["hearth"], ["indoor", "furniture"],
                  ["sb:fireplace", "sb:stone fireplace", "sb:white mantel fireplace"]),
    "olive": ([], ["food", "fruit"], ["om:1FAD2", "sb:olive sprig", "sb:bowl of olives"]),
    "doll": ([], ["toy"], ["om:1FA86", "sb:rag doll", "sb:kokeshi doll"]),
    "hedge": (["hedgerow"], ["plant", "garden"], ["sb:hedge", "sb:box hedge", "sb:flowering hedge"]),
    "branch": (["twig", "bough"], ["plant", "park"], ["sb:branch", "sb:leafy branch", "sb:blossom branch"]),
    "dock": (["pier", "jetty", "wharf"], ["sea"], ["sb:dock", "sb:stone quay", "sb:floating jetty"]),
    "silo": ([], ["farm", "building"], ["sb:silo", "sb:grain bin", "sb:twin silos"]),
    "hurdle": ([], ["sport"], ["sb:hurdle", "sb:show jumping fence", "sb:cone hurdle"]),
    "tunnel": ([], ["landscape", "road"], ["sb:tunnel", "sb:mountain tunnel", "sb:road tunnel"]),
    "ticket": ([], ["office"], ["om:1F3AB", "om:1F39F", "sb:boarding pass"]),
    "coin": ([], ["money"], ["om:1FA99", "sb:gold coin", "sb:stack of coins"]),
    "gift": (["present"], ["party"], ["om:1F381", "sb:wrapped gift", "sb:gift bag"]),
    "pottery": (["ceramics", "earthenware"], ["decoration"], ["om:1F3FA", "sb:jar and bowl", "sb:earthenware jug"]),
    "bus stop": ([], ["road", "street", "city"], ["om:1F68F", "sb:bus shelter", "sb:wooden bus shelter"]),
    "cheese": ([], ["food"], ["om:1F9C0", "sb:cheese wheel", "sb:block of swiss cheese"]),
    "meat": (["steak"], ["food"], ["om:1F969", "om:1F356", "sb:salami"]),
    "pineapple": ([], ["food", "fruit"], ["om:1F34D", "sb:pineapple", "sb:halved pineapple"]),
    "printer": ([], ["office", "electronics"], ["om:1F5A8", "sb:office printer", "sb:dot matrix printer"]),
    "ribbon": ([], ["decoration"], ["om:1F380", "sb:ribbon bow", "sb:prize rosette"]),
    "money": (["cash", "banknote"], ["money"], ["om:1F4B5", "om:1F4B0", "sb:bundle of banknotes"]),
}

#: The way each picture's subject looks or travels as drawn, read off the contact sheet by eye (the head of an
#: animal or a person in profile, the front of a vehicle): "left" or "right". A picture not listed faces the
#: viewer or has no front (a sofa, a cup, an owl, the lion's face). The scene stage mirrors a picture whose
#: facing is the other way from the one its layout asks for (``facing`` of the layout object); OpenMoji's
#: animals and vehicles mostly face left, Abstract Scenes' clipart mostly right, so no one default fits both.
FACING: dict[str, str] = {
    **dict.fromkeys((
        # animals
        "om:1F408", "om:1F408-200D-2B1B", "om:1F404", "om:1F402", "om:1F415", "om:1F429", "om:1F9AE", "om:1F40E",
        "om:1F411", "om:1F40F", "om:1F40D", "om:1F986", "om:1F418", "om:1F992", "om:1F993", "om:1F405", "om:1F412",
        "om:1F42A", "om:1F42B", "om:1F998", "om:1F98C", "om:E003", "om:1F410", "om:1F416", "om:1F413", "om:1F401",
        "om:1F407", "om:1F427", "om:1F422", "om:1F420", "om:1F40B", "om:1F433", "om:1F42C", "om:E001",
        "om:1F54A", "om:E009",
        # flamingo, goose, cricket (the grasshopper), leopard, rhinoceros, seal and swan
        "om:1F9A9", "om:1FABF", "om:1F997", "om:1F406", "om:1F98F", "om:1F9AD", "om:1F9A2",
        # people walking (Unicode's walking person walks to the left)
        "om:1F6B6", "om:1F6B6-200D-2642-FE0F", "om:1F6B6-200D-2640-FE0F",
        # vehicles and things with a front
        "om:1F6E5", "om:1F6A2", "om:1F68C", "om:1F690", "om:1F697", "om:1F699", "om:1F3CE", "om:1F695", "om:1F693",
        "om:1F682", "om:1F684", "om:1F69A", "om:1F6FB", "om:1F69B", "om:1F69C", "om:1F691", "om:1F692", "om:1F6F4",
        "om:1F6F5", "om:1F9BD", "om:E327", "as:s_6s", "om:1F6BD",
        # the bicycle's fork and handlebar and the motorcycle's headlight are on the left of their pictures
        "om:1F6B2", "om:1F3CD",
        # drawn for sketchbot in profile, head or front on the left like OpenMoji's (the polar bear is OpenMoji's)
        "sb:bicycle", "sb:motorcycle", "sb:horse", "sb:zebra", "sb:giraffe", "sb:elephant", "sb:mouse", "sb:lion",
        "sb:fox", "sb:wolf", "om:1F43B-200D-2744-FE0F", "sb:toilet", "sb:longboard", "sb:hen", "sb:goat", "sb:rabbit",
        "sb:kitchen chair", "sb:woolly sheep", "sb:holstein cow", "sb:pig", "sb:garden snail", "sb:bee", "sb:donkey",
        "sb:shark", "sb:sitting mouse",
        "sb:grazing horse", "sb:grazing zebra", "sb:trumpeting elephant", "sb:walking giraffe",
        "sb:walking bear", "sb:bmx bike", "sb:dirt bike",
        # vehicles drawn for sketchbot in profile, front on the left: the second ambulance, fire engine and tractor;
        # the carriages (their shafts, where the horse goes); the wooden wagon (its handle); the ride-on mower's
        # bonnet; the pram and the pushchair, pushed from their handles on the right
        "sb:box ambulance", "sb:ladder fire engine", "sb:loader tractor", "sb:carriage", "sb:open carriage",
        "sb:wooden wagon", "sb:ride-on mower", "sb:pram", "sb:folding pushchair",
        "sb:swimming dolphin", "sb:feeding flamingo", "sb:canada goose", "sb:brown locust", "sb:yawning hippo",
        "sb:hopping kangaroo", "sb:lying leopard", "sb:peacock in profile", "sb:white rhino", "sb:sea lion",
        "sb:black swan", "sb:sitting tiger", "sb:sea turtle", "sb:hermit crab", "sb:resting goose",
        "sb:spotted fawn",
        "sb:crawling baby",  # third pictures, round thirds8: the baby crawls head first to the left
        # third pictures, round thirds11: the container ship's bow, the patrol car's and the scooter's fronts, the
        # jogging stroller's front wheel (pushed from its handle on the right)
        "sb:container ship", "sb:patrol car", "sb:vespa scooter", "sb:jogging stroller",
        # Unicode's running person runs to the left, as the walking one walks
        "om:1F3C3", "om:1F3C3-200D-2642-FE0F", "om:1F3C3-200D-2640-FE0F",
        # the seated people look left, the way the mounts face, so most of them need no mirroring
        "sb:seated person", "sb:seated man", "sb:seated woman", "sb:seated boy", "sb:seated girl",
        # the lying people have the head on the left, at the headboard and pillow of the library's beds
        "sb:lying person", "sb:lying man", "sb:lying woman", "sb:lying boy", "sb:lying girl",
        # the lying cat and dog, head on the left as their standing pictures have it
        "sb:lying cat", "sb:lying dog",
        "sb:resting duck", "sb:covered wagon",  # third pictures of library labels that had two (group 1)
        # third pictures, round thirds7: the bonnets of the old fire engine, the tractor and the van ambulance,
        # the coach's shafts
        "sb:vintage fire engine", "sb:golden coach", "sb:blue tractor", "sb:battenburg ambulance",
        # third pictures of animals that had two (round thirds5), head on the left like the label's others
        "sb:pecking hen", "sb:lying tiger", "sb:resting flamingo", "sb:trotting rhino", "sb:peacock with fan",
        "sb:cockatoo", "sb:lying goat", "sb:braying donkey", "sb:kneeling camel",
        # third pictures, round thirds9: the animals in profile face left as the labels' others
        "sb:lying lion", "sb:howling wolf", "sb:sitting fox", "sb:frog on a lily pad", "sb:emperor penguin",
        "sb:upright dolphin", "sb:seal pup", "sb:swan with raised wings", "sb:butterfly with folded wings",
        "sb:pond snail",
        "sb:upright dolphin", "sb:seal pup", "sb:swan with raised wings", "sb:butterfly with folded wings",
        "sb:pond snail",
        "sb:upright dolphin", "sb:seal pup", "sb:swan with raised wings", "sb:butterfly with folded wings",
        "sb:pond snail",
        "sb:upright dolphin", "sb:seal pup",
        "sb:upright dolphin", "sb:seal pup",
        "sb:upright dolphin", "sb:seal pup",
    ), "left"),
    **dict.fromkeys((
        "as:a_1s", "as:a_2s", "as:a_5s", "as:a_3s", "om:1F41F", "om:E000", "om:1F988", "om:1F40C", "om:1F426",
        "om:1F41D", "om:1F99B",  # the hippopotamus walks to the right
        "as:hb0_0s", "as:hb1_0s", "as:hb0_11s", "as:hb1_11s",
        "om:2708", "om:1F6E9", "as:s_7s", "om:1F681", "as:s_0s", "om:1F680", "om:1FA91",
        "sb:blue wheelbarrow",  # it goes the way of its wheel
        "sb:wooden wheelbarrow",  # as the blue one (third pictures, round thirds11)
        "sb:wagon",  # the little wagon goes the way of its pull handle
        "om:E343",  # the push mower is pushed from its handle on the left
        "sb:reel mower",  # so is the reel mower (third pictures, round thirds11)
        "sb:rescue helicopter",  # its nose on the right, as the other helicopters (third pictures, round thirds7)
        "om:1FACD",  # OpenMoji's orca leaps to the right (the whale's others face left)
    ), "right"),
    "sb:black cab": "left",
}

#: Pictures of a person in a pose, by label: the scene stage swaps a person's standing picture for one of these
#: when the person is seated on a seat or a mount, or lies on a bed, a sofa or a bench (issue 12); ``search``
#: never offers them, so a standing or unspecified person keeps a standing picture. The child's are the boy's and
#: the girl's, as its standing ones are. A cat and a dog have a lying picture too (a pet lies on a bed, a sofa, a
#: chair, the floor or the grass: ``app.scene.seating``, ``app.scene.in_setting``).
POSED: dict[str, list[str]] = {
    "person": ["sb:seated person", "sb:lying person"], "man": ["sb:seated man", "sb:lying man"],
    "woman": ["sb:seated woman", "sb:lying woman"], "boy": ["sb:seated boy", "sb:lying boy"],
    "girl": ["sb:seated girl", "sb:lying girl"],
    "child": ["sb:seated boy", "sb:seated girl", "sb:lying boy", "sb:lying girl"],
    # a cat or a dog lying or sleeping on a bed, a sofa, a chair, the floor or the grass
    "cat": ["sb:lying cat"], "dog": ["sb:lying dog"],
}

#: The seated pictures (all of them side views): (hip, stature). hip: the point (x, y) where the figure rests on
#: its seat, the underside of the buttocks at the seat bone, to be put on a seat's line (SEAT). stature: the
#: height the same figure has standing, in the same units; a candidate name means the picture is drawn at the
#: scale of that standing picture (OpenMoji's person, man and woman), so its box height is the stature.
SEATED_HIP = (40.0, 44.0)  # the drawings' flat underside of the buttocks and thigh, on the outline's outer edge
CHILD_HIP = (40.0, 47.0)
SEATED: dict[str, tuple[tuple[float, float], float | str]] = {
    "sb:seated person": (SEATED_HIP, "om:1F9CD"),
    "sb:seated man": (SEATED_HIP, "om:1F9CD-200D-2642-FE0F"),
    "sb:seated woman": (SEATED_HIP, "om:1F9CD-200D-2640-FE0F"),
    # drawn a child's height of 57 units from crown to sole (margins included): the head is a bigger share
    "sb:seated boy": (CHILD_HIP, 57.0),
    "sb:seated girl": (CHILD_HIP, 57.0),
}
#: The lying pictures (side views, on the back, head on the left; the pets on the belly): (hip, stature) as for
#: SEATED. hip: the underside of the body at the hip, where it rests on a bed's or a seat's line (SEAT); the body from
#: shoulder to heel lies along that line. stature: as SEATED's (the adults drawn at the scale of the standing
#: pictures, so the length from crown to heel is about the box height of the standing figure).
LYING_HIP = (38.0, 43.0)  # the adults' flat back and legs, on the outline's outer edge
CHILD_LYING_HIP = (37.0, 45.5)
LYING: dict[str, tuple[tuple[float, float], float | str]] = {
    "sb:lying person": (LYING_HIP, "om:1F9CD"),
    "sb:lying man": (LYING_HIP, "om:1F9CD-200D-2642-FE0F"),
    "sb:lying woman": (LYING_HIP, "om:1F9CD-200D-2640-FE0F"),
    "sb:lying boy": (CHILD_LYING_HIP, 57.0),
    "sb:lying girl": (CHILD_LYING_HIP, 57.0),
    # the pets lie on the belly, head up: the hip is the underside below the haunch; drawn at the scale of their
    # standing pictures, so the stature (the standing picture's box height) sizes them as they stand
    "sb:lying cat": ((48.0, 54.0), "om:1F408"),
    "sb:lying dog": ((52.0, 55.0), "om:1F415"),
}
#: The pose of each table's pictures, as the library entries name it.
POSES: dict[str, dict[str, tuple[tuple[float, float], float | str]]] = {"seated": SEATED, "lying": LYING}

#: The seat line of every picture of the seats and mounts (app.layout.kinds.SEATS and RIDEABLE, and the toilet):
#: (x0, x1, y) in the file's units, the top of the surface one sits on as the picture shows it (the outer edge
#: of its outline), read off each picture rendered large on a grid and checked against the top edge of the
#: outline in the rendered line art. A seat seen from the front spans its cushion between the arms; a mount
#: spans the stretch of its back a saddle goes on (behind the withers, before the rump; a camel's hump, between
#: a bactrian camel's two); a cycle its saddle. The kick scooter has no seat: its line is the deck one stands on.
SEAT: dict[str, tuple[float, float, float]] = {
    "sb:bench": (6.0, 66.0, 41.0), "sb:garden bench": (14.0, 58.0, 33.0), "sb:green park bench": (14.0, 58.0, 35.0),
    "sb:sofa": (15.0, 57.0, 36.0), "om:1F6CB": (13.0, 52.0, 45.5), "sb:chesterfield sofa": (17.0, 55.0, 39.0),
    "om:1FA91": (24.0, 54.0, 33.0), "om:E141": (21.0, 52.0, 34.0), "sb:kitchen chair": (16.0, 44.0, 35.0),
    "om:1F6BD": (15.0, 42.0, 29.0), "sb:toilet": (10.0, 46.0, 32.0), "sb:front toilet": (14.0, 58.0, 29.0),
    "om:1F40E": (28.0, 46.0, 25.5), "sb:horse": (39.0, 55.0, 23.5), "sb:grazing horse": (36.0, 52.0, 23.7),
    "om:1F993": (30.0, 48.0, 25.5), "sb:zebra": (39.0, 55.0, 23.5), "sb:grazing zebra": (36.0, 52.0, 23.7),
    "om:E001": (27.0, 46.0, 25.5), "sb:donkey": (39.0, 55.0, 23.5),
    "om:1F42A": (42.0, 51.0, 14.5), "om:1F42B": (40.5, 44.5, 21.0),
    # the braying donkey's back behind its raised neck, the kneeling camel's hump (round thirds5)
    "sb:braying donkey": (43.0, 56.0, 23.3), "sb:kneeling camel": (43.0, 52.0, 20.0),
    "om:1F418": (32.0, 50.0, 19.5), "sb:elephant": (34.0, 52.0, 16.5), "sb:trumpeting elephant": (42.0, 52.0, 19.2),
    "om:1F6B2": (41.0, 48.0, 24.75), "sb:bicycle": (36.0, 48.0, 21.0), "sb:bmx bike": (40.0, 50.0, 27.0),
    "om:1F3CD": (36.0, 50.0, 30.5), "sb:motorcycle": (29.0, 44.0, 27.0), "sb:dirt bike": (31.0, 52.0, 25.0),
    "om:1F6F4": (28.0, 50.0, 51.0), "om:1F6F5": (40.0, 57.0, 28.5),
    "sb:vespa scooter": (41.0, 58.0, 31.0),  # its saddle (third pictures, round thirds11)
    # a bed's line is the top of its blanket between the headboard and the footboard, where one lies on the bed
    # (the pillow at the headboard end is a little higher: the lying figures' heads are too)
    "om:1F6CF": (8.0, 65.0, 29.7), "sb:bed": (13.0, 60.0, 32.0),
    "sb:bunk bed": (13.0, 60.0, 44.0),  # the lower bunk's blanket: one lies in the bed, not on its roof
    # boats and ships: the deck what is on them stands on, the same way (the top of the hull's outline between
    # the bow and the stern, clear of a mast, a cabin or a superstructure; a canoe's gunwale); a thing "on a boat"
    # rests there, not on the top of its sail (app.scene.generator's rest_on_supports)
    # (a sloping deck: the stretch near one height, the speedboat's behind its windscreen, the motor boat's middle)
    "om:26F5": (18.0, 56.0, 39.3), "om:1F6A4": (12.0, 36.0, 36.6), "om:1F6E5": (20.0, 44.0, 40.2),
    "om:1F6F6": (10.0, 62.0, 26.4), "om:1F6A2": (33.0, 45.0, 24.6), "om:1F6F3": (16.0, 56.0, 30.0),
    "sb:container ship": (5.0, 16.0, 37.0),  # the foredeck before the containers (round thirds11)
    # dishes and boards seen from above the front: what is on them rests on the face they show, not on the top
    # of the picture, which is the back rim ("a sandwich on a plate" stood on the far edge, above the dish). Their
    # line is the row six tenths of the way from the back rim's outer edge to the front rim down the middle column
    # (a thing's front foot is nearer the viewer than the dish's middle), spanning the dish's floor at that row (a
    # plate's well, a tray's floor inside its rim, a board without its handle), read off the rendered line art as
    # the seats' lines are. The plate with cutlery (1F37D) is seen from above: the row is as far down its circle.
    "sb:plate": (20.0, 52.0, 39.0), "om:1F37D": (24.0, 48.0, 40.0), "sb:blue-rimmed plate": (18.0, 54.0, 41.0),
    "sb:tray": (16.0, 56.0, 36.0), "sb:wooden tray": (16.0, 56.0, 31.0), "sb:round tray": (13.0, 59.0, 46.0),
    "sb:cutting board": (8.0, 50.0, 34.0), "sb:flat cutting board": (14.0, 58.0, 47.0),
    "sb:round cutting board": (10.0, 58.0, 39.0),
    # bridges seen from the side: the deck, the top of the outline under the railing (what is on a bridge drives
    # or walks there, not on the top of the railing); the humpback footbridge's curved deck the stretch near its
    # crown
    "sb:bridge": (4.0, 68.0, 29.0), "sb:arch bridge": (4.0, 68.0, 31.0), "sb:humpback footbridge": (26.0, 46.0, 31.5),
}

#: The windows of every picture of a vehicle one rides inside (car, taxi, police car, bus, truck, train, tram,
#: ambulance, fire engine, tractor; issue 12): rectangles (x, y, w, h) in the file's units, left to right, each the
#: inside of one pane a passenger's head and shoulders would be seen through, as the picture draws it. Measured on
#: the colour picture rendered at 20 px a unit: the biggest rectangle, edges on a quarter unit, that is at least
#: 97 % of the pane's fill (line ink excluded), then each edge whose quarter-unit strip was under 75 % fill moved
#: in; so a slanted pane's rectangle keeps to its upright part. A vehicle seen from the front lists its windscreen
#: (the driver is seen through it). A bus's glass band is split by its door; the locomotive's (1F682) cab window
#: is filled black, inside its frame lines. Left out: the racing car (1F3CE), an open cockpit with no glass.
WINDOWS: dict[str, tuple[tuple[float, float, float, float], ...]] = {
    "om:1F697": ((31, 33.5, 23, 5.25),),
    "om:1F699": ((36, 29.25, 9, 6.25),),
    "om:1F695": ((31, 34, 23, 5.5),),
    "om:1F696": ((25.75, 28.25, 19.5, 8),),
    "om:1F693": ((31.25, 33.25, 22.75, 5.25),),
    "om:1F694": ((25.5, 28.25, 19.75, 8),),
    "om:1F68C": ((13, 38, 26.5, 3.75), (46.5, 38, 19.25, 4)),
    "om:1F690": ((23, 35.5, 6, 4.25), (34.25, 32, 24.75, 7.5)),
    "om:1F68D": ((20, 21, 30, 11.75),),
    "om:1F69A": ((24.75, 37, 8, 4),),
    "om:1F6FB": ((27.5, 30.75, 5.5, 5.5), (36.25, 29.5, 4, 6.75)),
    "om:1F69B": ((11.5, 34.25, 3.25, 5.75),),
    "om:1F686": ((25, 18, 21, 8.75),),
    "om:1F682": ((49.5, 20.5, 6.5, 8.25),),
    "om:1F684": ((28.5, 28.5, 6.25, 3.75), (49.25, 28.75, 18.75, 6.75)),
    "om:1F68A": ((25, 19, 21, 13),),
    "om:1F68B": ((22.5, 33.25, 4.25, 8.5), (35.5, 33.25, 4, 8.5), (48.25, 33.5, 4.25, 8.25), (61.5, 33.5, 4, 8.25)),
    "om:1F691": ((21.5, 33, 4.25, 4.25),),
    "om:1F692": ((11.5, 35.25, 4, 4), (23.25, 35.75, 8, 4.5)),
    "om:1F69C": ((38.5, 25, 9, 5.25),),
    "sb:box ambulance": ((15, 30, 7, 6),),
    "sb:ladder fire engine": ((12.25, 30, 7.75, 5),),
    "sb:loader tractor": ((39, 16, 20, 12),),
    "sb:black cab": ((25, 24, 10, 9), (40, 24, 14, 9)),
    "sb:vintage fire engine": ((27.25, 24.25, 4.5, 5.5),),
    "sb:heritage tram": ((11.25, 25.25, 5.5, 7.5), (22.25, 25.25, 5.5, 7.5), (33.25, 25.25, 5.5, 7.5),
                         (44.25, 25.25, 5.5, 7.5), (55.25, 25.25, 5.5, 7.5)),
    "sb:blue tractor": ((42.25, 18.25, 15.5, 11.5),),
    "sb:battenburg ambulance": ((17.5, 23.25, 9.25, 7.5),),
    "sb:patrol car": ((29, 29, 7, 5), (41, 29, 6, 5)),
}

#: Pictures that show only the head of what they stand for (OpenMoji's lion, frog, fox and wolf, second to the
#: whole bodies drawn for sketchbot): drawn at this share of the layout box, about a head's size beside the body
#: the box is sized for, so the scene holds a fox's head, not a fox-sized head.
DRAWN_SCALE: dict[str, float] = dict.fromkeys(("om:1F981", "om:1F438", "om:1F98A", "om:1F43A"), 0.5)


NOTES = {
    "sofa": "om:1F6CB is OpenMoji's 'couch and lamp': a sofa with a small lamp beside it; sb:sofa is a plain sofa.",
    "chair": "om:E141 is an armchair.",
    "child": "Abstract Scenes boy/girl in another pose.",
    "bear": "OpenMoji's bear (1F43B) is a face only, so the whole-body bear comes from Abstract Scenes; the second "
            "picture is OpenMoji's polar bear (1F43B-200D-2744-FE0F), a whole body; the third a brown bear on all "
            "fours drawn for sketchbot.",
    "bowl": "sb:bowl is an empty bowl (OpenMoji's cooked rice, 1F35A, was looked at: its line art does not show a "
            "bowl).",
    "computer": "second pictures drawn for sketchbot (sb:) for frequent nouns of COCO captions that had one: "
                "computer (a desktop with its tower), pole (a wooden utility pole), door, shower (a cubicle), window, "
                "bathtub (on feet), rock (two boulders), swing (a swing set), mirror (a standing oval), candle (in a "
                "candlestick), box (a taped cardboard box), pitcher (a water jug), street light (a lantern on a "
                "post), basket (a picnic basket), bush (with berries), bridge (a stone arch), chicken (a hen), goat, "
                "rabbit and palm tree.",
    "church": "om:1F492 is OpenMoji's 'wedding': a church with a heart over its door.",
    "bottle": "as:e_3s is the Abstract Scenes ketchup bottle (a squeeze bottle).",
    "cloud": "as:s_5s is the Abstract Scenes rain cloud, raindrops under it.",
    "mouse": "the animal; sb:mouse is a whole-body mouse drawn for sketchbot (the computer mouse is not a picture "
             "of it).",
    "bicycle": "second pictures drawn for sketchbot (sb:) for the COCO categories that had one picture, so that "
               "'replace the X' has one to change to: bicycle, motorcycle, fire hydrant (yellow), stop sign, parking "
               "meter (two heads), bench (with armrests), horse, elephant, zebra, giraffe, backpack, tie, suitcase "
               "(trolley), skis, snowboard, baseball bat, baseball glove, skateboard, surfboard (a longboard lying "
               "flat), tennis racket, wine glass, fork (alone), knife, spoon, bowl, banana (a bunch), sandwich, "
               "broccoli, carrot, donut, potted plant, bed, toilet, tv (an old set with an aerial), laptop, mouse, "
               "remote, cell phone (a flip phone), microwave, oven (a gas stove), toaster, sink (a kitchen sink), "
               "refrigerator (side by side), vase (with flowers), scissors, teddy bear, hair drier and toothbrush.",
    "fork": "OpenMoji has fork and knife together.",
    "chicken": "OpenMoji's 'chicken' (1F414) is a head only: the rooster is used.",
    "lion": "sb:lion is drawn for sketchbot (no source has a whole-body lion); OpenMoji's lion (1F981), a face "
            "only, is the second picture, drawn at half the box.",
    "frog": "sb:frog is drawn for sketchbot, seen from above (no source has a whole-body frog); OpenMoji's frog "
            "(1F438), a face only, is the second picture, drawn at half the box.",
    "fox": "sb:fox is drawn for sketchbot (no source has a whole-body fox); OpenMoji's fox (1F98A), a face only, "
           "is the second picture, drawn at half the box.",
    "wolf": "sb:wolf is drawn for sketchbot (no source has a whole-body wolf); OpenMoji's wolf (1F43A), a face "
            "only, is the second picture, drawn at half the box.",
    "baby": "sb:sitting baby is a whole baby drawn for sketchbot; OpenMoji's baby (1F476), a swaddled baby, head "
            "and shoulders, is the second picture.",
    "tennis ball": "more second pictures drawn for sketchbot (sb:): tennis ball, egg (in an egg cup), onion, "
                   "chocolate (a bar), pillow (a cushion), tray, cage (a pet cage), branch (with leaves), curtain "
                   "(tied back), toothpaste (a tube), bookshelf (with books), clock tower (under a spire), baby and "
                   "wave. Looked at and left out: a cheese wheel, which looked like a cake tin.",
    "picture": "second pictures drawn for sketchbot (sb:) for less frequent labels: picture (a framed landscape), "
               "grapes, strawberry, pear, watermelon (whole), cookie, gift, ladder (a step ladder), broom (a push "
               "broom), pig, penguin, snail, teapot, bin (a pedal bin), cactus (in a pot), butterfly, beer (a pint), "
               "briefcase, coin, log (a pile), hot air balloon, tablet, radio, washing machine and printer. Looked at "
               "and left out: a stack of coins, which looked like a roll of tape. And toilet paper (a roll), fire "
               "extinguisher (with its hose), pineapple, pancake (a stack), french fries (in a carton), bee and guitar "
               "(acoustic); a mango was left out: it looked like an orange. And donkey, shark, shopping cart (a "
               "trolley), wheelbarrow, feather and ribbon (a bow); a swan was left out: its neck did not read.",
    "person": "third pictures of people: OpenMoji's running person, man and woman (1F3C3), whole bodies in profile.",
    "bus": "om:1F68D is OpenMoji's oncoming bus, seen from the front.",
    "cup": "third pictures drawn for sketchbot (sb:) for COCO categories: cup (a paper coffee cup), spoon (a wooden "
           "spoon), knife (a kitchen knife), chair (a kitchen chair from the side), table (round, on a pedestal), tv "
           "(a flat screen), refrigerator (a round-topped one), toothbrush (electric), kite (a diamond kite), pizza "
           "(a slice), potted plant (a flower in a pot), sheep and cow.",
    "toaster": "more third pictures drawn for sketchbot (sb:) for COCO categories: sofa (a buttoned chesterfield), "
               "bed (a bunk bed; its seat line is the lower bunk), toilet (from the front), laptop (open at an "
               "angle), cell phone (a smartphone showing its apps), keyboard (a black one in perspective, with its "
               "cable), mouse (the animal, sitting up), remote (lying at a slant, coloured keys), microwave (its "
               "door open), oven (its door let down), toaster (a rounded red one), sink (a basin on a vanity unit), "
               "vase (blue-and-white porcelain), scissors (shut), hair drier (pink, pointing up), wine glass (white "
               "wine), fork (a wooden handle), banana (half peeled), apple (cut in half), sandwich (a sub roll), "
               "orange (a wedge), broccoli (a head on a long stalk, lying), carrot (a bunch of three), hot dog "
               "(from the side, mustard) and donut (chocolate, from above). The third bowl is OpenMoji's steaming "
               "bowl (1F35C), a bowl of noodles with chopsticks. Looked at and changed before they were kept: a "
               "halved apple whose pips and core line made a face, a hot dog without the far half of its bun, a "
               "hair drier whose handle floated under it.",
    "horse": "third pictures drawn for sketchbot (sb:) for COCO's animals, vehicles, street furniture, bags and sports "
             "things, a different view or kind of each (OpenMoji 17 has no other whole picture of them; its mammoth, "
             "carousel horse, baggage claim and the riders were looked at): horse and zebra grazing, elephant "
             "(trumpeting, its trunk raised), giraffe (walking, its neck forward), bear (a brown bear walking on all "
             "fours), bicycle (a BMX), motorcycle (a dirt bike), bench (a green park bench with iron ends), traffic "
             "light (on a yellow back plate, with visors), fire hydrant (a slim silver one with a red cap), stop sign "
             "(seen at a slant), parking meter (a pay station), backpack (a hiking rucksack with a rolled mat), "
             "suitcase (a hard blue case), tie (a bow tie), frisbee (in flight), skis (lying flat), snowboard (at a "
             "slant), skateboard (from above), surfboard (a finned shortboard from below), baseball bat (aluminium), "
             "baseball glove (a catcher's mitt holding a ball), tennis racket (blue, open throat) and teddy bear "
             "(standing).",
    "umbrella": "om:1F302 is OpenMoji's closed umbrella.",
    "cake": "om:1F370 is OpenMoji's shortcake: a slice of cake.",
    "clock": "om:1F552 is a clock face (three o'clock), as a wall clock.",
    "handbag": "om:1F45B is OpenMoji's purse, a small clasp bag.",
    "plate": "sb:plate is a plain plate seen at a low angle; om:1F37D is OpenMoji's 'fork and knife with plate' "
             "(the plate from above, the main thing, with the cutlery beside it).",
    "pan": "sb:pan is a frying pan from the side; om:1F373 ('cooking') is a frying pan from above with an egg in it.",
    "net": "sb:net is a tennis net between its posts; om:1F945 is OpenMoji's goal net (the net in a goal frame).",
    "shelf": "sb:shelf is a free-standing set of empty shelves, sb:wall shelf one board on two brackets.",
    "tower": "sb:tower is a stone tower; om:1F5FC (Tokyo tower) and om:E205 (Eiffel tower) are particular towers "
             "standing on a strip of ground.",
    "pitcher": "om:E153 is OpenMoji's milk jug (a pitcher for pouring; the baseball pitcher is a person).",
    "shower": "om:1F6BF is a shower head with its spray (no cubicle).",
    "hay bale": "'hay' and 'bale' find the round bale: a bale shows the hay.",
    "bin": "'trash can' and 'garbage can' are the lexicon's (it reads them as bin); here they would make 'can' a "
           "bin by word search.",
    "cabinet": "om:1F5C4 is a file cabinet (a cabinet of drawers).",
    "sign": "sb:sign is a street sign on its post; om:E094 is OpenMoji's signpost (direction boards on a post). "
            "'stop sign' keeps its own picture.",
    "traffic cone": "'cone' alone finds the traffic cone (by word search); 'ice cream cone' is the ice cream and "
                    "'pine cone' has no picture.",
    "grasshopper": "om:1F997 is OpenMoji's cricket, drawn as a grasshopper (the two look alike).",
    "leaf": "om:1F343 ('leaf fluttering in wind') has two short wind lines beside the leaf.",
    "log": "om:1FAB5 is OpenMoji's 'wood': a cut log.",
    "boat": "the OpenMoji boats (26F5, 1F6A4, 1F6E5) stand in a patch of water; the import removes the water and "
            "closes the hull (BOAT_WATER), so a boat on a road draws no sea. The canoe (1F6F6) is unchanged.",
    "fire hydrant": "drawn for sketchbot (sb:), as are vase, microwave, oven, refrigerator, sink (a pedestal "
                    "washbasin), surfboard, parking meter, snowboard, remote, toaster and hair drier: OpenMoji has "
                    "no picture of them.",
    "curtain": "drawn for sketchbot (sb:), as are pole, shelf, bookshelf, fence, bush, tower, clock tower, tray, "
               "carriage (horse-drawn, without its horse), counter (a kitchen counter), cabinet, bridge, hay bale, "
               "cage (a birdcage), celery, toothpaste, wagon (a little wagon), traffic cone, sign, street light, "
               "pillow, net, pram, license plate, cutting board and urinal: OpenMoji has no whole picture of them.",
    "ramp": "drawn for sketchbot (sb:), as are salad, fireplace, hedge, branch, dock, silo, hurdle and tunnel: "
            "OpenMoji has no picture of them (its green salad, 1F957, has line art that does not show the leaves). "
            "The ramp is a skateboard quarter pipe.",
    "dock": "sb:dock is a wooden pier on piles over water, sb:stone quay a quay wall; 'pier', 'jetty' and 'wharf' "
            "find them.",
    "rope": "om:1FAA2 is OpenMoji's knot: a rope tied in a knot.",
    "doll": "om:1FA86 is OpenMoji's nesting dolls (a matryoshka), the only doll there is: it stands in for any doll; "
            "sb:rag doll, the second, is a doll drawn for sketchbot.",
    "pottery": "om:1F3FA is OpenMoji's amphora, a piece of pottery ('amphora' itself stays the vase's synonym).",
    "meat": "om:1F969 is a cut of meat (a steak), om:1F356 meat on a bone.",
    "bus stop": "om:1F68F is a bus stop sign on its post, without a shelter; sb:bus shelter is a shelter with its "
                "sign; sb:wooden bus shelter a wooden country shelter, its sign on a post beside it.",
    "ship": "third pictures (round thirds11) drawn for sketchbot (sb:), another kind or view of each: ship (a "
            "container ship), police car (a black and white patrol car), scooter (a Vespa-style motor scooter), pram "
            "(a three-wheeled jogging stroller), hot air balloon (blue with zigzag bands), hotel (a pink seaside hotel"
            " under a sign on its roof), tunnel (a road running into a concrete portal in a hillside), bus stop (a "
            "wooden shelter), wheelbarrow (a wooden one heaped with cuttings), slide (a tower with a wavy chute), "
            "sandbox (a sandpit in a tyre), ramp (a half pipe), ladder (an extension ladder), hurdle (a pole across "
            "two cones), lawn mower (a push reel mower) and wheelchair (seen from the front).",
    "ambulance": "second pictures drawn for sketchbot (sb:) for vehicles, buildings and fixtures that had one: "
                 "ambulance (a box ambulance), fire engine (its ladder raised), tractor (red, with a front loader), "
                 "carriage (an open carriage, its hood folded), lawn mower (a ride-on mower), pram (a folding "
                 "pushchair), wagon (wooden, with slatted sides), hospital (a central block with wings), hotel (a "
                 "tower with a vertical sign), school (a schoolhouse with a bell tower), silo (a metal grain bin), "
                 "tunnel (a road tunnel into a rocky mountain), dock (a stone quay with a bollard and tyres), "
                 "fountain (two tiers), bus stop (a shelter), fireplace (stone, with a chimney breast), grill (an "
                 "open trolley barbecue, its grate on top), counter (a white kitchen counter with an oven) and urinal"
                 " (a floor-standing stall). The vehicles in profile record their facing (FACING), the new ones front"
                 " on the left as OpenMoji's; the new ambulance, fire engine and tractor their windows (WINDOWS). "
                 "Looked at and changed before they were kept: a covered wagon (a wagon is sized as a child's wagon, "
                 "so it was drawn a metre long), a gas grill with its hood shut (what is on the grill rested on the "
                 "lid). OpenMoji 17's love hotel (1F3E9) was looked at for the hotel and left out: a pink tower with "
                 "a heart does not read as one.",
    "money": "om:1F4B5 is a dollar banknote ('cash', 'banknote'); om:1F4B0, the second, OpenMoji's money bag.",
    "apple tree": "second pictures drawn for sketchbot (sb:) for food, plants and things outside COCO that had one: "
                  "apple tree (a bumpy crown on a forked trunk), bouquet (roses in a paper cone), celery (one stalk "
                  "lying), cheese (a wheel with a wedge cut out, its holes in the cut faces), cutting board (lying "
                  "flat), doll (a rag doll), hay bale (a square bale), hedge (a clipped box hedge at an angle), "
                  "hurdle (a show jumping fence), license plate (a yellow one), mango (half a mango cut into cubes), "
                  "olive (a sprig with black olives), pottery (a terracotta jar and a glazed bowl), rainbow (a whole "
                  "arch), ramp (a straight kicker), rope (a coil), salad (on a plate, from above), sandbox (a wooden "
                  "one with a bucket and spade), spaghetti (with meatballs on a plate) and traffic cone (knocked "
                  "over). The money's second is OpenMoji's money bag (1F4B0); its euro, pound and yen banknotes "
                  "(1F4B6, 1F4B7, 1F4B4) were looked at: the dollar note's picture in other colours. Third pictures: "
                  "money (a bundle of banknotes) and hay bale (three square bales stacked). Looked at and left out: a "
                  "jar of stuffed olives (in rows, they looked like eyes), celery sticks in a glass (their lines "
                  "through the glass read as bars) and a wheelchair ramp (what stands on it would rest on its "
                  "handrail, the top of its picture).",
    "tiger": "second pictures drawn for sketchbot (sb:) for animals outside COCO that had one (OpenMoji 17 has no "
             "other whole picture of them), another pose, kind or view of each: tiger (sitting), leopard (lying down),"
             " monkey (sitting, from the front), kangaroo (a grey one in mid-hop), rhinoceros (two-horned, its head "
             "low), hippopotamus (yawning), dolphin (swimming level), seal (a sea lion sitting up), turtle (a sea "
             "turtle swimming), octopus (swimming, arms trailing), crab (a blue crab from above), flamingo (feeding, "
             "its neck arched down), goose (a Canada goose), swan (a black swan), peacock (in profile, its train down)"
             " and grasshopper (a brown locust). Third pictures: crab (a hermit crab in its shell) and goose (a grey "
             "goose sitting). Looked at and left out: a snow leopard, whose stiff legs read as a stool's.",
    "french fries": "'fry' is the language stage's singular of 'fries'; 'french' alone finds the fries by word search.",
    "microphone": "third pictures drawn for sketchbot (sb:) for labels that had two (round thirds8), another kind or "
                  "view of each: microphone (a chrome one of the fifties in its yoke on a desk base), baseball "
                  "(turned, its seams round the upper left and lower right), baby (crawling, head on the left), camera"
                  " (an instant camera with a rainbow stripe), paper (three sheets fanned out), newspaper (held open, "
                  "a spread of two pages), fireplace (a white mantelpiece round an arched grate), sunglasses "
                  "(aviators), helmet (a cycling helmet), snowman (in a bobble hat and a scarf), bin (a green wheelie "
                  "bin), gift (a gift bag, tissue paper out of its top) and traffic cone (a road works cone with a "
                  "lamp on top). Looked at and left out: the instant camera's photo sticking out underneath (the "
                  "camera stood on it), a rope lying in an S (it read as a worm) and a roll of raffle tickets (it read"
                  " as a roll of tape).",
    "guitar": "third pictures (round thirds12) drawn for sketchbot (sb:) for labels that had two, another kind or "
              "view of each: guitar (a classical guitar standing upright), teapot (a brass Moroccan teapot), "
              "basketball (a worn one turned, its seams seen obliquely), balloon (a heart-shaped foil balloon), "
              "briefcase (a leather satchel), tablet (a white one held landscape), washing machine (a top-loader with "
              "a sock hanging out), printer (a dot matrix printer and its fan-fold paper), radio (a wooden cathedral "
              "radio), grill (a gas barbecue), broom (an upright broom, its bristles cut at a slant), shovel (a snow "
              "shovel), doll (a Japanese kokeshi), fire extinguisher (a big one on a wheeled trolley), license plate "
              "(a motorcycle's squarer plate in two rows), toilet paper (a roll on a wall holder), tennis ball "
              "(turned, its seam waving across it) and urinal (seen from the front and to the left); the football's "
              "is OpenMoji's rugby ball (1F3C9). Drawn and left out: a urinal in profile (it read as a hood dryer) "
              "and an egg-shaped urinal by a privacy screen (it read as a toilet seen from above).",
    "pole": "third pictures drawn for sketchbot (sb:) for labels that had two (group thirds3), another kind of each: "
            "sign (a yellow diamond warning sign on its post), pole (a red and white banded post), counter (a "
            "wooden bar counter with a foot rail), bathtub (a blue-panelled bath heaped with foam), mushroom (a "
            "tall parasol mushroom), cage (a hamster cage with a wheel), clock tower (a brick one with a green "
            "dome), bookshelf (a low white shelf of six cubes), picture (a portrait in a gold frame), pitcher (a "
            "terracotta one with a round belly) and cookie (a sandwich cookie, cream between two biscuits). Looked at "
            "and left out: OpenMoji's placard (1FAA7) for the sign, a part of its colour not outlined, and its "
            "brown mushroom (1F344-200D-1F7EB), too like E0C8.",
    "fence": "third pictures drawn for sketchbot (sb:) for library labels that had two (group 1 of the thirds): "
             "fence (iron railings on a brick wall), plate (blue-rimmed, seen from higher up), basket (a wicker "
             "laundry basket), mirror (a round wall mirror on a cord), bush (a topiary ball in a pot), ice cream (two "
             "scoops on a waffle cone), rock (a flat slab), curtain (a blue one drawn closed), duck (a mallard "
             "sitting low, as on water, without the water), church (of stone, from the side, a tower on the left) "
             "pillow (two pillows, one on the other), boot (a green wellington) and wagon (a covered wagon, its pole "
             "on the left, without its horses). Drawn and left out: a roast ham (it read as a pan).",
    "window": "third pictures (issue 12: 'replace the X' twice shows a third) for things, places and food that had "
              "two, drawn for sketchbot (sb:) but the mountain's, which is OpenMoji's Mount Fuji (1F5FB): window "
              "(arched, with shutters), box (open, its flaps up), house (two floors), door (swung open), lamp (an "
              "angled desk lamp), bucket (wooden, with hoops), tray (round, silver), onion (a red onion halved), "
              "taxi (a London black cab), toothpaste (a tube standing on its cap), branch (cherry blossom), swing (a "
              "tyre on a rope from a bough), rabbit (sitting, seen from the front), egg (a boiled egg halved), "
              "pancake (tossed from its pan), pottery (an earthenware jug), palm tree (leaning over an island) and "
              "drink (a can of soda).",
    "building": "third pictures (last of each label's candidates) for labels that had two: building (OpenMoji's "
                "classical building, om:1F3DB), and drawn for sketchbot: shelf (a white cube shelf with two bins), "
                "computer (an old beige all-in-one with its keyboard), glasses (round brown reading glasses), candle "
                "(a red pillar candle on a saucer), shower (a rain shower head on a wall arm, its drops), pan (a "
                "saucepan with its lid), net (a fishing landing net), bridge (a humpback footbridge with red "
                "railings), cabinet (a china cabinet, plates behind glass), flag (a striped flag on a tall pole) and "
                "street light (a lamp post of three globes). OpenMoji's chequered flag (1F3C1) was looked at and "
                "left out: its black squares have no outline for the pen. Then deer (a spotted fawn, head on the "
                "left like the others) and cutting board (a round board; a knife drawn lying on it was taken off: "
                "'a knife on a cutting board' would show two).",
    "carriage": "third pictures (round thirds7) drawn for sketchbot (sb:), another kind or view of each: wave (a "
                "barrel, its lip thrown over the hollow into foam), carriage (a gilded state coach under a crown, "
                "its shafts on the left), sun (an orange disc in a ring of rounded rays), fire engine (an old one "
                "with a long bonnet and a ladder on top) and tram (a cream and green streetcar with a trolley pole)."
                " Then hospital (a white block with bands of blue glass, a red cross on its roof tower), fire (a "
                "campfire on a log behind a row of stones), tent (an orange dome tent, its door open) and tractor (a "
                "blue one with a cab). The coach, the fire engine and the tractor record their facing, the fire "
                "engine, the tram and the tractor their windows. Then dock (a floating jetty: a plank deck on floats "
                "between two mooring piles, a lifebuoy on one), silo (two concrete silos under domed caps, a "
                "catwalk between them), shopping cart (a trolley full of shopping) and school (a two-storey brick "
                "school with a clock in its pediment and a flag on the roof). Then castle (a pink fairy-tale castle "
                "between two towers under blue cones), rocket (a white launch rocket standing on red fins) and "
                "ambulance (a yellow van with green checks and a blue light, FACING left, its windscreen in "
                "WINDOWS). Drawn and left out: a black and white patrol car (too thin: its pen lines were half its "
                "area) and a bus stop with a bench (the same). OpenMoji's shuttle (E20B), motorised wheelchair "
                "(1F9BC), shooting star (1F320) and ferry (26F4) were looked at: their line art leaves a fifth or "
                "more of their colour unoutlined. Then star (a twinkling star of four long points), fountain (a "
                "round basin, a tall jet falling back to both sides) and helicopter (a red and white rescue "
                "helicopter, its nose on the right as the others'). Drawn and left out: a half moon with craters "
                "(it read as a wedge of cheese).",
}

# OpenMoji boats stand in a patch of water (fill #92d3f5 + a wavy black waterline), so "a boat on the road" would
# draw water on the road. hexcode -> (a string unique to each element to drop: the water fill, the waterline and
# the invisible water frame; a line that closes the hull where the waterline used to be its bottom edge).
BOAT_WATER: dict[str, tuple[tuple[str, ...], str]] = {
    "26F5": (('d="m64.4414,44.7846v18.7598', 'd="m8.1621,44.7846c2.68', 'points="64.4414 63.5444'),
             "M20.48 47.32L52.04 47.29"),
    "1F6A4": (('d="M68,47v22H4V47h1c3', 'd="M5,47c3,0,9,3,15,3', 'points="68,39.0208'),
              "M22.23 49.74L30.63 50.37C41.5 50.88 58.77 51.46 58.77 51.46L63.45 47.07"),
    "1F6E5": (('d="m68,47.0208h-.9583', 'd="m5.0417,47.0208c3', 'points="67.9643 48.1099'),
              "M21.45 50H60V47.02"),
}
_ELEMENT = r"<(?:path|polyline|polygon|line)\b[^>]*{}[^>]*/>"


def strip_water(hexcode: str, line: str, colour: str) -> tuple[str, str]:
    """Remove a boat's water patch and waterline from both files and close its hull (see BOAT_WATER).

    Each marker must remove at least one element of the colour file (which holds the line group too), so a
    changed OpenMoji release fails loudly instead of silently keeping the water.
    """
    markers, closing = BOAT_WATER[hexcode]
    for marker in markers:
        pattern = re.compile(_ELEMENT.format(re.escape(marker)))
        colour, n = pattern.subn("", colour)
        if n == 0:
            raise ValueError(f"openmoji {hexcode}: no element matches {marker!r}")
        line = pattern.sub("", line)
    hull = f'<path {_LINE} d="{closing}"/>'
    line, colour = (t.replace('<g id="line">', '<g id="line">' + hull, 1) for t in (line, colour))
    return line, colour

# --- line art drawn for sketchbot: (72 x 72 viewBox, stroke #000 width 2, OpenMoji style) -----------------
_LINE = 'fill="none" stroke="#000" stroke-linecap="round" stroke-linejoin="round" stroke-width="2"'


def _art(parts: list[tuple[str, str]], details: str = "", transform: str = "",
         fills: tuple[tuple[str, str], ...] = ()) -> tuple[str, str]:
    """(colour layer, line layer) from filled shapes, each outlined by the same element in the line layer.

    parts: (fill, element without its paint), e.g. ("#d22f27", 'circle cx="16" cy="46" r="11"'); drawn in
    order, later on top. details: inner lines of the line layer (elements without paint, drawn with _LINE).
    Outlining every fill with its own element is what keeps the pen's outlines closed around the silhouette.
    fills: shapes of the colour layer alone, under the parts, whose outline is drawn in the details as an open
    line where they show (a body whose edge runs on under a mane or a leg's top under the body): the pen does
    not draw edges a viewer cannot see.
    """
    col = "".join(f'<{el} fill="{fill}"/>' for fill, el in (*fills, *parts))
    lin = "".join(f'<{el} {_LINE}/>' for _, el in parts)
    elements = [el for el in details.split("|") if el.strip()]
    for el in (*(el for _, el in parts), *elements):
        if el.count('"') % 2:
            raise ValueError(f"unbalanced quotes in {el!r}")
    lin += "".join(f"<{el} {_LINE}/>" for el in elements)
    if transform:
        col, lin = (f'<g transform="{transform}">{t}</g>' for t in (col, lin))
    return col, lin


# the grazing horse's and zebra's silhouette (body, neck and lowered head as one outline), legs and hooves
_GRAZER = ('path d="M24 27C32 24 50 24 56 26C62 27 64 32 63 37C62 42 58 45 54 45H30C25 45 22 43 21 40L15 51'
           'C14 55 13 59 11 61C9 62.5 6 62.5 5 60.5C4 56 5 50 8 45C11 38 16 30 24 27z"')
_GRAZER_LEGS = 'path d="M24 42h4v18h-4zM30 42h4v18h-4zM47 42h4v18h-4zM53 42h4v18h-4z"'
_GRAZER_HOOVES = 'path d="M24 60h4v3h-4zM30 60h4v3h-4zM47 60h4v3h-4zM53 60h4v3h-4z"'


def _coord(v: float) -> str:
    return f"{v:.2f}".rstrip("0").rstrip(".")


def _frilled_ellipse(cx: float, cy: float, rx: float, ry: float, waves: int, depth: float) -> str:
    """A closed ellipse with ``waves`` scallops round its edge, a lettuce leaf's frill (an element without paint)."""
    pts = []
    for k in range(waves * 8):
        t = 2 * math.pi * k / (waves * 8)
        f = 1 + depth * abs(math.sin(waves * t / 2))
        pts.append((cx + rx * f * math.cos(t), cy + ry * f * math.sin(t)))
    return 'path d="M' + "L".join(f"{_coord(x)} {_coord(y)}" for x, y in pts) + 'z"'


def _coil(cx: float, cy: float, r0: float, r1: float, gap: float, width: float, squash: float,
          tail: float) -> tuple[str, list[str]]:
    """A rope coiled flat on the ground, seen from in front and above: the outline (an element without paint) of a
    tube ``width`` thick along a spiral from radius r0 to r1, ``gap`` between the middles of two turns, then
    straight on for ``tail`` (the loose end), all in the ground's plane squashed by ``squash`` in height; and short
    lines across the tube, one every ``width`` along it, where its strands twist."""
    b = gap / (2 * math.pi)
    end = (r1 - r0) / b
    pts = [((r0 + b * t) * math.cos(t), (r0 + b * t) * math.sin(t)) for t in (end * k / 240 for k in range(241))]
    (ax, ay), (bx, by) = pts[-2], pts[-1]
    n = math.hypot(bx - ax, by - ay)
    pts += [(bx + k * tail * (bx - ax) / n, by + k * tail * (by - ay) / n) for k in (0.5, 1.0)]
    left, right, along = [], [], [0.0]
    for i, (x, y) in enumerate(pts):
        (ax, ay), (bx, by) = pts[max(i - 1, 0)], pts[min(i + 1, len(pts) - 1)]
        n = math.hypot(bx - ax, by - ay)
        nx, ny = -(by - ay) / n, (bx - ax) / n
        left.append((x + width / 2 * nx, y + width / 2 * ny))
        right.append((x - width / 2 * nx, y - width / 2 * ny))
        if i:
            along.append(along[-1] + math.hypot(x - pts[i - 1][0], y - pts[i - 1][1]))

    def p(q: tuple[float, float]) -> str:
        return f"{_coord(cx + q[0])} {_coord(cy + squash * q[1])}"

    def at(d: float) -> int:
        return min(range(len(pts)), key=lambda i: abs(along[i] - d))

    ring = left + right[::-1]
    outline = f'path d="M{p(ring[0])}' + "".join(f"L{p(q)}" for q in ring[1:]) + 'z"'
    twists = [f'path d="M{p(left[at(d)])}L{p(right[at(d + 0.6 * width)])}"'
              for d in (k * width for k in range(1, int(along[-1] / width)))]
    return outline, twists


_ROPE, _ROPE_TWISTS = _coil(36, 40, 5.0, 27.9, 11.0, 9.0, 0.6, 12.0)

SKETCHBOT_SVGS: dict[str, tuple[str, str]] = {
    # name: (colour-layer shapes, line-layer shapes)
    "table": (
        '<rect x="6" y="24" width="60" height="6" fill="#a57939"/>'
        '<rect x="11" y="30" width="4" height="30" fill="#6a462f"/><rect x="57" y="30" width="4" height="30" '
        'fill="#6a462f"/><rect x="15" y="30" width="42" height="4" fill="#6a462f"/>',
        f'<path {_LINE} d="M6 24h60v6H6z"/><path {_LINE} d="M11 30v30h4V34h42v26h4V30"/>',
    ),
    "bench": (
        '<rect x="8" y="22" width="56" height="6" fill="#a57939"/><rect x="8" y="31" width="56" height="6" '
        'fill="#a57939"/><rect x="6" y="42" width="60" height="5" fill="#a57939"/>'
        '<rect x="12" y="47" width="4" height="13" fill="#3f3f3f"/><rect x="56" y="47" width="4" height="13" '
        'fill="#3f3f3f"/>',
        f'<path {_LINE} d="M8 22h56v6H8z"/><path {_LINE} d="M8 31h56v6H8z"/><path {_LINE} d="M6 42h60v5H6z"/>'
        f'<path {_LINE} d="M14 37v5M58 37v5"/><path {_LINE} d="M12 47v13h4V47M56 47v13h4V47"/>',
    ),
    "sofa": (
        '<path fill="#d22f27" d="M13 22c0-3 2-5 5-5h36c3 0 5 2 5 5v16H13z"/>'
        '<path fill="#ea5a47" d="M5 33c0-3 2-5 5-5s5 2 5 5v4h42v-4c0-3 2-5 5-5s5 2 5 5v22H5z"/>'
        '<rect x="15" y="37" width="42" height="9" fill="#ea5a47"/>'
        '<rect x="9" y="55" width="4" height="5" fill="#6a462f"/><rect x="59" y="55" width="4" height="5" '
        'fill="#6a462f"/>',
        f'<path {_LINE} d="M13 28v-6c0-3 2-5 5-5h36c3 0 5 2 5 5v6"/>'
        f'<path {_LINE} d="M5 33c0-3 2-5 5-5s5 2 5 5v22H5zM57 33c0-3 2-5 5-5s5 2 5 5v22H57z"/>'
        f'<path {_LINE} d="M15 37h42v9H15zM15 46h42v9H15zM36 37v9"/>'
        f'<path {_LINE} d="M9 55v5h4v-5M59 55v5h4v-5"/>',
    ),
    "lamp": (
        '<path fill="#fcea2b" d="M24 8h24l8 18H16z"/><rect x="34" y="26" width="4" height="32" fill="#9b9b9a"/>'
        '<path fill="#3f3f3f" d="M24 64c0-4 5-6 12-6s12 2 12 6z"/>',
        f'<path {_LINE} d="M24 8h24l8 18H16z"/><path {_LINE} d="M36 26v32"/>'
        f'<path {_LINE} d="M24 64c0-4 5-6 12-6s12 2 12 6z"/>',
    ),
    "fire hydrant": (
        '<rect x="32" y="7" width="8" height="5" fill="#d22f27"/>'
        '<path fill="#ea5a47" d="M23 23c0-7 6-11 13-11s13 4 13 11z"/>'
        '<rect x="20" y="23" width="32" height="5" fill="#d22f27"/><rect x="24" y="28" width="24" height="27" '
        'fill="#ea5a47"/><rect x="16" y="33" width="8" height="9" fill="#ea5a47"/><rect x="48" y="33" width="8" '
        'height="9" fill="#ea5a47"/><rect x="12" y="31" width="4" height="13" fill="#d22f27"/><rect x="56" y="31" '
        'width="4" height="13" fill="#d22f27"/><circle cx="36" cy="40" r="4.5" fill="#d22f27"/>'
        '<rect x="20" y="55" width="32" height="7" fill="#d22f27"/>',
        f'<path {_LINE} d="M32 12V7h8v5"/><path {_LINE} d="M23 23c0-7 6-11 13-11s13 4 13 11"/>'
        f'<path {_LINE} d="M20 23h32v5H20z"/><path {_LINE} d="M24 28v27M48 28v27"/>'
        f'<path {_LINE} d="M24 33h-8v9h8M48 33h8v9h-8"/><path {_LINE} d="M16 31h-4v13h4zM56 31h4v13h-4z"/>'
        f'<circle {_LINE} cx="36" cy="40" r="4.5"/><path {_LINE} d="M20 55h32v7H20z"/>',
    ),
    "vase": (
        '<path fill="#61b2e4" d="M27 9h18c0 3-4 5-4 9 0 6 15 10 15 24 0 9-6 15-11 18H27c-5-3-11-9-11-18 0-14 15-18 '
        '15-24 0-4-4-6-4-9z"/><path fill="#ffffff" d="M17.5 35h37c.8 2 1.3 4.3 1.4 7H16.1c.1-2.7.6-5 1.4-7z"/>'
        '<path fill="#1e50a0" d="M26 60h20l2 4H24z"/>',
        f'<path {_LINE} d="M27 9h18c0 3-4 5-4 9 0 6 15 10 15 24 0 9-6 15-11 18H27c-5-3-11-9-11-18 0-14 15-18 15-24 '
        f'0-4-4-6-4-9z"/><path {_LINE} d="M17.5 35h37M16.1 42h39.8"/><path {_LINE} d="M31 18h10"/>'
        f'<path {_LINE} d="M26 60l-2 4h24l-2-4"/>',
    ),
    "microwave": (
        '<rect x="5" y="17" width="62" height="38" rx="2" fill="#d0cfce"/>'
        '<rect x="10" y="22" width="38" height="28" rx="2" fill="#3f3f3f"/>'
        '<ellipse cx="29" cy="44" rx="13" ry="3" fill="#9b9b9a"/>'
        '<rect x="55" y="22" width="8" height="5" fill="#b1cc33"/>'
        '<rect x="9" y="55" width="6" height="3" fill="#3f3f3f"/><rect x="57" y="55" width="6" height="3" '
        'fill="#3f3f3f"/>',
        f'<rect {_LINE} x="5" y="17" width="62" height="38" rx="2"/><rect {_LINE} x="10" y="22" width="38" '
        f'height="28" rx="2"/><ellipse {_LINE} cx="29" cy="44" rx="13" ry="3"/><path {_LINE} d="M52 17v38"/>'
        f'<rect {_LINE} x="55" y="22" width="8" height="5"/>'
        f'<path {_LINE} d="M56 32h0M59 32h0M62 32h0M56 36h0M59 36h0M62 36h0M56 40h0M59 40h0M62 40h0"/>'
        f'<circle {_LINE} cx="59" cy="47" r="3"/><path {_LINE} d="M9 55v3h6v-3M57 55v3h6v-3"/>',
    ),
    "oven": (
        '<rect x="13" y="8" width="46" height="54" rx="2" fill="#d0cfce"/>'
        '<rect x="13" y="8" width="46" height="10" fill="#9b9b9a"/>'
        '<rect x="19" y="30" width="34" height="24" rx="2" fill="#3f3f3f"/>'
        '<path fill="#f1b31c" d="M22 48h28v3H22z"/>'
        '<rect x="15" y="62" width="5" height="3" fill="#3f3f3f"/><rect x="52" y="62" width="5" height="3" '
        'fill="#3f3f3f"/>',
        f'<rect {_LINE} x="13" y="8" width="46" height="54" rx="2"/><path {_LINE} d="M13 18h46"/>'
        f'<circle {_LINE} cx="20" cy="13" r="2"/><circle {_LINE} cx="28" cy="13" r="2"/>'
        f'<circle {_LINE} cx="44" cy="13" r="2"/><circle {_LINE} cx="52" cy="13" r="2"/>'
        f'<path {_LINE} d="M33 12h6v2h-6z"/><path {_LINE} d="M20 25h32M22 22v3M50 22v3"/>'
        f'<rect {_LINE} x="19" y="30" width="34" height="24" rx="2"/><path {_LINE} d="M22 48h28"/>'
        f'<path {_LINE} d="M15 62v3h5v-3M52 62v3h5v-3"/>',
    ),
    "refrigerator": (
        '<rect x="19" y="5" width="34" height="58" rx="3" fill="#d0cfce"/>'
        '<rect x="24" y="11" width="3" height="8" fill="#9b9b9a"/><rect x="24" y="30" width="3" height="14" '
        'fill="#9b9b9a"/><rect x="21" y="63" width="5" height="3" fill="#3f3f3f"/><rect x="46" y="63" width="5" '
        'height="3" fill="#3f3f3f"/>',
        f'<rect {_LINE} x="19" y="5" width="34" height="58" rx="3"/><path {_LINE} d="M19 25h34"/>'
        f'<path {_LINE} d="M24 11h3v8h-3zM24 30h3v14h-3z"/><path {_LINE} d="M21 63v3h5v-3M46 63v3h5v-3"/>',
    ),
    "sink": (
        '<path fill="#ffffff" d="M9 31h54v4c0 9-11 15-27 15S9 44 9 35z"/>'
        '<path fill="#d0cfce" d="M31 49h10v9l3 5H28l3-5z"/>'
        '<path fill="#9b9b9a" d="M34 31V18c0-3 2-5 5-5h4c3 0 5 2 5 5v3h-4v-2c0-1-.5-2-1.5-2H40c-1 0-2 1-2 2v12z"/>'
        '<rect x="22" y="27" width="6" height="4" rx="1" fill="#61b2e4"/><rect x="52" y="27" width="6" height="4" '
        'rx="1" fill="#ea5a47"/>',
        f'<path {_LINE} d="M9 31h54v4c0 9-11 15-27 15S9 44 9 35z"/><path {_LINE} d="M9 35h54"/>'
        f'<path {_LINE} d="M31 50v8l-3 5h16l-3-5v-8"/>'
        f'<path {_LINE} d="M34 31V18c0-3 2-5 5-5h4c3 0 5 2 5 5v3h-4v-2c0-1-.5-2-1.5-2H40c-1 0-2 1-2 2v12"/>'
        f'<rect {_LINE} x="22" y="27" width="6" height="4" rx="1"/>'
        f'<rect {_LINE} x="52" y="27" width="6" height="4" rx="1"/>',
    ),
    "surfboard": (
        '<path fill="#f1b31c" d="M36 4c8 10 11 26 10 40-1 10-4 18-10 20-6-2-9-10-10-20-1-14 2-30 10-40z"/>'
        '<path fill="#ea5a47" d="M33 14l3-4 3 4v47.5c-1 1.5-2 2.3-3 2.5-1-.2-2-1-3-2.5z"/>',
        f'<path {_LINE} d="M36 4c8 10 11 26 10 40-1 10-4 18-10 20-6-2-9-10-10-20-1-14 2-30 10-40z"/>'
        f'<path {_LINE} d="M33 61.5V14l3-4 3 4v47.5"/><path {_LINE} d="M36 64c2 3 8 2 10 5s8 2 10 0"/>',
    ),
    "parking meter": (  # a single-head meter on a post: head with a dial window and a coin slot
        '<path fill="#9b9b9a" d="M28 6h16c3 0 5 2 5 5v12c0 3-2 5-5 5H28c-3 0-5-2-5-5V11c0-3 2-5 5-5z"/>'
        '<rect x="27" y="10" width="18" height="8" rx="2" fill="#d0cfce"/>'
        '<rect x="33" y="28" width="6" height="34" fill="#3f3f3f"/><rect x="28" y="62" width="16" height="4" '
        'fill="#3f3f3f"/>',
        f'<path {_LINE} d="M28 6h16c3 0 5 2 5 5v12c0 3-2 5-5 5H28c-3 0-5-2-5-5V11c0-3 2-5 5-5z"/>'
        f'<path {_LINE} d="M29 10h14c1 0 2 1 2 2v4c0 1-1 2-2 2H29c-1 0-2-1-2-2v-4c0-1 1-2 2-2z"/>'
        f'<path {_LINE} d="M36 17l3-5"/><path {_LINE} d="M33 23h6"/>'
        f'<path {_LINE} d="M33 28v34M39 28v34"/><path {_LINE} d="M28 62h16v4H28z"/>',
    ),
    "snowboard": (  # a board seen from above, two bindings
        '<path fill="#61b2e4" d="M14 26h44c6 0 10 4 10 10s-4 10-10 10H14C8 46 4 42 4 36s4-10 10-10z"/>'
        '<rect x="18" y="29" width="10" height="14" rx="2" fill="#3f3f3f"/>'
        '<rect x="44" y="29" width="10" height="14" rx="2" fill="#3f3f3f"/>',
        f'<path {_LINE} d="M14 26h44c6 0 10 4 10 10s-4 10-10 10H14C8 46 4 42 4 36s4-10 10-10z"/>'
        f'<path {_LINE} d="M20 29h6c1 0 2 1 2 2v10c0 1-1 2-2 2h-6c-1 0-2-1-2-2V31c0-1 1-2 2-2z"/>'
        f'<path {_LINE} d="M46 29h6c1 0 2 1 2 2v10c0 1-1 2-2 2h-6c-1 0-2-1-2-2V31c0-1 1-2 2-2z"/>',
    ),
    "remote": (  # a TV remote control seen from the front: power button, a round pad, rows of buttons
        '<rect x="26" y="5" width="20" height="62" rx="7" fill="#3f3f3f"/>'
        '<circle cx="36" cy="13" r="2.5" fill="#ea5a47"/><circle cx="36" cy="28" r="6" fill="#d0cfce"/>'
        '<g fill="#9b9b9a"><rect x="30" y="40" width="4" height="3" rx="1"/><rect x="38" y="40" width="4" '
        'height="3" rx="1"/><rect x="30" y="47" width="4" height="3" rx="1"/><rect x="38" y="47" width="4" '
        'height="3" rx="1"/><rect x="30" y="54" width="4" height="3" rx="1"/><rect x="38" y="54" width="4" '
        'height="3" rx="1"/></g>',
        f'<rect {_LINE} x="26" y="5" width="20" height="62" rx="7"/>'
        f'<circle {_LINE} cx="36" cy="13" r="2.5"/><circle {_LINE} cx="36" cy="28" r="6"/>'
        f'<circle {_LINE} cx="36" cy="28" r="2"/>'
        f'<path {_LINE} d="M30 41.5h4M38 41.5h4M30 48.5h4M38 48.5h4M30 55.5h4M38 55.5h4"/>',
    ),
    "toaster": (  # a two-slot toaster with its lever, two slices of toast standing up
        '<path fill="#a57939" d="M22 14c0-2 2-4 5-4h2c3 0 5 2 5 4v10H22zM38 14c0-2 2-4 5-4h2c3 0 5 2 5 4v10H38z"/>'
        '<rect x="10" y="22" width="52" height="38" rx="9" fill="#d0cfce"/>'
        '<rect x="62" y="34" width="5" height="5" rx="1" fill="#3f3f3f"/>'
        '<rect x="15" y="60" width="6" height="3" fill="#3f3f3f"/><rect x="51" y="60" width="6" height="3" '
        'fill="#3f3f3f"/>',
        f'<path {_LINE} d="M22 22v-8c0-2 2-4 5-4h2c3 0 5 2 5 4v8M38 22v-8c0-2 2-4 5-4h2c3 0 5 2 5 4v8"/>'
        f'<rect {_LINE} x="10" y="22" width="52" height="38" rx="9"/><path {_LINE} d="M20 22h16M36 22h16"/>'
        f'<path {_LINE} d="M62 34h5v5h-5"/><path {_LINE} d="M15 60v3h6v-3M51 60v3h6v-3"/>'
        f'<path {_LINE} d="M18 50h36"/>',
    ),
    "hair drier": (  # side view: barrel with nozzle and air intake, the handle below, a cord
        '<rect x="14" y="14" width="38" height="20" rx="10" fill="#ea5a47"/>'
        '<path fill="#3f3f3f" d="M5 18h9v12H5z"/><circle cx="54" cy="24" r="8" fill="#d0cfce"/>'
        '<path fill="#ea5a47" d="M34 32h10l-2 26c0 2-2 3-4 3h-2c-2 0-3-1-3-3z"/>',
        f'<rect {_LINE} x="14" y="14" width="38" height="20" rx="10"/><path {_LINE} d="M14 18H5v12h9"/>'
        f'<circle {_LINE} cx="54" cy="24" r="8"/><path {_LINE} d="M50 20l8 8M50 28l8-8"/>'
        f'<path {_LINE} d="M34 34l-1 24c0 2 1 3 3 3h2c2 0 4-1 4-3l2-24"/><path {_LINE} d="M36 40h5"/>'
        f'<path {_LINE} d="M37 61c0 4-4 6-8 6s-9-2-12 0"/>',
    ),
    # --- drawn for the "Scene fidelity" issue: common COCO-caption nouns OpenMoji has no whole picture of ---
    "plate": (  # a dinner plate seen at a low angle: rim, well and the plate's edge
        '<ellipse cx="36" cy="41" rx="30" ry="10" fill="#9b9b9a"/><ellipse cx="36" cy="38" rx="30" ry="10" '
        'fill="#ffffff"/><ellipse cx="36" cy="38" rx="18" ry="5.5" fill="#d0cfce"/>',
        f'<ellipse {_LINE} cx="36" cy="38" rx="30" ry="10"/><path {_LINE} d="M6 38v3c0 5.5 13.4 10 30 10s30-4.5 '
        f'30-10v-3"/><ellipse {_LINE} cx="36" cy="38" rx="18" ry="5.5"/>',
    ),
    "pole": (  # a plain metal pole on a foot, with a cap
        '<path fill="#9b9b9a" d="M33 9c0-2 1.3-3 3-3s3 1 3 3v52h-6z"/><rect x="28" y="61" width="16" height="5" '
        'fill="#3f3f3f"/>',
        f'<path {_LINE} d="M33 61V9c0-2 1.3-3 3-3s3 1 3 3v52"/><path {_LINE} d="M28 61h16v5H28z"/>'
        f'<path {_LINE} d="M33 14h6"/>',
    ),
    "pan": (  # a frying pan, seen from the side and a little above, its handle to the right
        '<path fill="#3f3f3f" d="M6 31c0 6 1.5 11 4.5 13.5C14.5 48 21 49 28 49s13.5-1 17.5-4.5C48.5 42 50 37 50 31z"/>'
        '<ellipse cx="28" cy="31" rx="22" ry="7" fill="#9b9b9a"/>'
        '<path fill="#6a462f" d="M49 34l16.5-6.5c1.5-.6 3 0 3.4 1.4s-.3 2.8-1.8 3.4L51 39z"/>',
        f'<path {_LINE} d="M6 31c0 6 1.5 11 4.5 13.5C14.5 48 21 49 28 49s13.5-1 17.5-4.5C48.5 42 50 37 50 31"/>'
        f'<ellipse {_LINE} cx="28" cy="31" rx="22" ry="7"/>'
        f'<path {_LINE} d="M49.5 34l16-6.5c1.5-.6 3 0 3.4 1.4s-.3 2.8-1.8 3.4L51 39"/>',
    ),
    "shelf": (  # a free-standing set of shelves seen from a little above: three open compartments, deep inside
        '<rect x="15" y="4" width="42" height="58" fill="#a57939"/>'
        + "".join(f'<path fill="#d0cfce" d="M18 {y}h36l-4 4v7H22v-7z"/><path fill="#9b9b9a" d="M18 {y}l4 4v9l-4 '
                  f'3zM54 {y}l-4 4v9l4 3z"/>' for y in (7, 25, 43))
        + '<rect x="17" y="62" width="5" height="3" fill="#3f3f3f"/><rect x="50" y="62" width="5" height="3" '
        'fill="#3f3f3f"/>',
        f'<path {_LINE} d="M15 4h42v58H15z"/>'
        + "".join(f'<path {_LINE} d="M18 {y}h36v14H18zM22 {y + 4}h28v7H22zM18 {y}l4 4M54 {y}l-4 4M18 {y + 14}l4-3M54 '
                  f'{y + 14}l-4-3"/>' for y in (7, 25, 43))
        + f'<path {_LINE} d="M17 62v3h5v-3M50 62v3h5v-3"/>',
    ),
    "wall shelf": (  # one board on two brackets, as fixed to a wall
        '<rect x="6" y="28" width="60" height="6" fill="#a57939"/>'
        '<path fill="#3f3f3f" d="M14 34h5v3l8 8v4h-3L14 39z"/><path fill="#3f3f3f" d="M58 34h-5v3l-8 8v4h3l10-10z"/>',
        f'<path {_LINE} d="M6 28h60v6H6z"/><path {_LINE} d="M14 34v5l10 10h3v-4l-8-8v-3"/>'
        f'<path {_LINE} d="M58 34v5L48 49h-3v-4l8-8v-3"/>',
    ),
    "bookshelf": (  # a bookcase: three shelves of books
        '<rect x="12" y="6" width="48" height="54" fill="#a57939"/>'
        '<rect x="16" y="10" width="40" height="12" fill="#6a462f"/><rect x="16" y="26" width="40" height="12" '
        'fill="#6a462f"/><rect x="16" y="42" width="40" height="12" fill="#6a462f"/>'
        '<rect x="17" y="12" width="5" height="10" fill="#d22f27"/><rect x="22" y="13" width="4" height="9" '
        'fill="#61b2e4"/><rect x="26" y="11" width="5" height="11" fill="#f1b31c"/><rect x="31" y="13" width="4" '
        'height="9" fill="#b1cc33"/><path fill="#ea5a47" d="M37 13l4-1 3 10-4 1z"/>'
        '<rect x="17" y="29" width="4" height="9" fill="#1e50a0"/><rect x="21" y="28" width="5" height="10" '
        'fill="#f1b31c"/><rect x="26" y="30" width="4" height="8" fill="#d22f27"/><rect x="41" y="28" width="5" '
        'height="10" fill="#b1cc33"/><rect x="46" y="29" width="4" height="9" fill="#61b2e4"/><rect x="50" y="27" '
        'width="5" height="11" fill="#ea5a47"/>'
        '<rect x="17" y="44" width="5" height="10" fill="#b1cc33"/><rect x="22" y="45" width="4" height="9" '
        'fill="#ea5a47"/><rect x="26" y="43" width="5" height="11" fill="#61b2e4"/><rect x="31" y="45" width="4" '
        'height="9" fill="#f1b31c"/><rect x="35" y="44" width="5" height="10" fill="#d22f27"/><rect x="40" y="45" '
        'width="4" height="9" fill="#1e50a0"/>'
        '<rect x="14" y="60" width="5" height="4" fill="#3f3f3f"/><rect x="53" y="60" width="5" height="4" '
        'fill="#3f3f3f"/>',
        f'<path {_LINE} d="M12 6h48v54H12z"/><path {_LINE} d="M16 10h40v12H16zM16 26h40v12H16zM16 42h40v12H16z"/>'
        f'<path {_LINE} d="M17 22V12h5v10M22 22v-9h4v9M26 22V11h5v11M31 22v-9h4v9M37 13l4-1 3 10-4 1z"/>'
        f'<path {_LINE} d="M17 38v-9h4v9M21 38V28h5v10M26 38v-8h4v8M41 38V28h5v10M46 38v-9h4v9M50 38V27h5v11"/>'
        f'<path {_LINE} d="M17 54V44h5v10M22 54v-9h4v9M26 54V43h5v11M31 54v-9h4v9M35 54V44h5v10M40 54v-9h4v9"/>'
        f'<path {_LINE} d="M14 60v4h5v-4M53 60v4h5v-4"/>',
    ),
    "fence": (  # a wooden picket fence: five pointed pickets on two rails
        '<rect x="4" y="28" width="64" height="5" fill="#6a462f"/><rect x="4" y="48" width="64" height="5" '
        'fill="#6a462f"/>'
        + "".join(f'<path fill="#a57939" d="M{x} 62V22l4-6 4 6v40z"/>' for x in (6, 19, 32, 45, 58)),
        "".join(f'<path {_LINE} d="M{x} 62V22l4-6 4 6v40z"/>' for x in (6, 19, 32, 45, 58))
        + "".join(f'<path {_LINE} d="M{x} 28h5M{x} 33h5M{x} 48h5M{x} 53h5"/>' for x in (14, 27, 40, 53))
        + f'<path {_LINE} d="M6 28H4v5h2M6 48H4v5h2M66 28h2v5h-2M66 48h2v5h-2"/>',
    ),
    "rail fence": (  # a post-and-rail fence: three posts, two rails
        '<rect x="4" y="26" width="64" height="6" fill="#a57939"/><rect x="4" y="42" width="64" height="6" '
        'fill="#a57939"/>'
        + "".join(f'<rect x="{x}" y="18" width="7" height="44" fill="#6a462f"/>' for x in (8, 32.5, 57)),
        "".join(f'<path {_LINE} d="M{x} 62V18h7v44z"/>' for x in (8, 32.5, 57))
        + f'<path {_LINE} d="M8 26H4v6h4M8 42H4v6h4M64 26h4v6h-4M64 42h4v6h-4"/>'
        + f'<path {_LINE} d="M15 26h17.5M15 32h17.5M15 42h17.5M15 48h17.5"/>'
        + f'<path {_LINE} d="M39.5 26H57M39.5 32H57M39.5 42H57M39.5 48H57"/>',
    ),
    "bush": (  # a round leafy shrub: its foliage over a few short stems
        '<path fill="#6a462f" d="M29 58h14l3 6H26z"/>'
        '<path fill="#5c9e31" d="M12 59c-5 0-8-4-7-9 1-4 4-6 7-6-2-6 2-12 8-13 1-7 7-12 14-11 4-5 12-5 16 0 6 0 11 '
        '5 10 11 5 2 8 7 6 12 4 2 5 6 4 9-1 4-4 6-8 6z"/>'
        '<path fill="#b1cc33" d="M25 34c2-4 6-5 9-4-3 1-5 3-6 6zM45 28c3-2 7-1 9 2-3-1-5 0-7 2zM17 47c1-3 4-4 '
        '7-4-2 1-4 3-4 5z"/>',
        f'<path {_LINE} d="M12 59c-5 0-8-4-7-9 1-4 4-6 7-6-2-6 2-12 8-13 1-7 7-12 14-11 4-5 12-5 16 0 6 0 11 5 10 11 '
        f'5 2 8 7 6 12 4 2 5 6 4 9-1 4-4 6-8 6z"/><path {_LINE} d="M29 59l-3 5h20l-3-5M33 59l-1 5M39 59l1 5"/>'
        f'<path {_LINE} d="M12 45c2 0 4 1 5 2M20 32c2 0 4 1 5 2M34 21c2 1 3 3 3 5M50 21c1 1 1 3 0 4M60 32c-1 1-2 3-1 '
        f'5M66 44c-2 0-3 1-4 3M30 48c2-3 6-4 9-3M42 40c2-2 5-2 7 0"/>',
    ),
    "tower": (  # a round stone tower with battlements, arrow slits and a door
        '<path fill="#d0cfce" d="M22 6h6v4h5V6h6v4h5V6h6v12l-4 4v42H26V22l-4-4z"/>'
        '<path fill="#3f3f3f" d="M34 30c0-1 1-2 2-2s2 1 2 2v6h-4zM34 44c0-1 1-2 2-2s2 1 2 2v6h-4z"/>'
        '<path fill="#6a462f" d="M31 64V58c0-3 2-5 5-5s5 2 5 5v6z"/>',
        f'<path {_LINE} d="M22 6h6v4h5V6h6v4h5V6h6v12l-4 4v42H26V22l-4-4z"/><path {_LINE} d="M22 18h28M26 22h20"/>'
        f'<path {_LINE} d="M34 36v-6c0-1 1-2 2-2s2 1 2 2v6zM34 50v-6c0-1 1-2 2-2s2 1 2 2v6z"/>'
        f'<path {_LINE} d="M31 64V58c0-3 2-5 5-5s5 2 5 5v6"/><path {_LINE} d="M20 64h32"/>',
    ),
    "clock tower": (  # a tall brick clock tower with a spire (Big Ben-like)
        '<path fill="#6a462f" d="M25 20L36 3l11 17z"/><rect x="24" y="20" width="24" height="5" fill="#a57939"/>'
        '<rect x="26" y="25" width="20" height="41" fill="#f1b31c"/><circle cx="36" cy="34" r="7" fill="#ffffff"/>'
        '<path fill="#6a462f" d="M33 66v-9c0-2 1.3-3 3-3s3 1 3 3v9z"/><rect x="33" y="43" width="6" height="6" '
        'fill="#3f3f3f"/>',
        f'<path {_LINE} d="M25 20L36 3l11 17"/><path {_LINE} d="M24 20h24v5H24z"/><path {_LINE} d="M26 25v41h20V25"/>'
        f'<circle {_LINE} cx="36" cy="34" r="7"/><path {_LINE} d="M36 34v-4.5M36 34l3 2"/>'
        f'<path {_LINE} d="M33 43h6v6h-6z"/><path {_LINE} d="M33 66v-9c0-2 1.3-3 3-3s3 1 3 3v9"/>'
        f'<path {_LINE} d="M22 66h28"/>',
    ),
    "tray": (  # a serving tray seen from the front and above: rim with two handle slots, floor, front edge
        '<path fill="#9b9b9a" d="M14 26h44l10 16v4H4v-4z"/><path fill="#d0cfce" d="M19 29h34l6.5 10h-47z"/>'
        '<rect x="4" y="42" width="64" height="4" fill="#3f3f3f"/>',
        f'<path {_LINE} d="M14 26h44l10 16H4z"/><path {_LINE} d="M19 29h34l6.5 10h-47z"/>'
        f'<path {_LINE} d="M4 42v4h64v-4"/>'
        f'<path {_LINE} d="M10 36l2.5-4M62 36l-2.5-4"/>',
    ),
    "carriage": (  # a horse-drawn carriage seen from the side (no horse): coach, driver's box, wheels, shafts
        '<path fill="#1e50a0" d="M26 12h26c2 0 3 1 3 3v27H23V15c0-2 1-3 3-3z"/>'
        '<rect x="29" y="16" width="8" height="9" fill="#92d3f5"/><rect x="41" y="16" width="9" height="9" '
        'fill="#92d3f5"/><path fill="#6a462f" d="M10 30h13v12H14z"/><rect x="20" y="42" width="38" height="4" '
        'fill="#6a462f"/><path fill="#3f3f3f" d="M2 35l12 1.5v3L2 38.5z"/>'
        '<circle cx="49" cy="52" r="11" fill="#a57939"/><circle cx="20" cy="55" r="8" fill="#a57939"/>'
        '<circle cx="49" cy="52" r="2.5" fill="#3f3f3f"/><circle cx="20" cy="55" r="2" fill="#3f3f3f"/>',
        f'<path {_LINE} d="M23 42V15c0-2 1-3 3-3h26c2 0 3 1 3 3v27"/><path {_LINE} d="M29 16h8v9h-8zM41 16h9v9h-9z"/>'
        f'<path {_LINE} d="M39 12v30"/><path {_LINE} d="M23 30H10l4 12"/><path {_LINE} d="M14 42h44v4H20"/>'
        f'<path {_LINE} d="M14 36.5L2 35v3.5l12 1.5"/>'
        f'<circle {_LINE} cx="49" cy="52" r="11"/><circle {_LINE} cx="49" cy="52" r="2.5"/>'
        f'<path {_LINE} d="M49 41v8.5M49 54.5V63M38 52h8.5M51.5 52H60"/>'
        f'<circle {_LINE} cx="20" cy="55" r="8"/><circle {_LINE} cx="20" cy="55" r="2"/>'
        f'<path {_LINE} d="M20 47v6M20 57v6M12 55h6M22 55h6"/>',
    ),
    "open carriage": _art(  # an open carriage: a red body on springs, its hood folded, a driver's seat in front
        [("#3f3f3f", 'path d="M44 26C44 17 51 11 60 10L63 26z"'),
         ("#6a462f", 'rect x="28" y="20" width="12" height="6"'), ("#6a462f", 'path d="M8 18H20V26H12z"'),
         ("#d22f27", 'path d="M12 26H63L59 35.5C58.4 37 57 38 55.5 38H26C23.5 38 22 37 21 35L16 31H12z"'),
         ("#6a462f", 'path d="M16 42L2 37.5V40.5L16 45z"'), ("#f1b31c", 'circle cx="50" cy="50" r="12"'),
         ("#3f3f3f", 'circle cx="50" cy="50" r="2.5"'), ("#f1b31c", 'circle cx="20" cy="54" r="8"'),
         ("#3f3f3f", 'circle cx="20" cy="54" r="2"')],
        'circle cx="50" cy="50" r="9"|circle cx="20" cy="54" r="5.5"|path d="M52.4 50.6L58.7 52.3M50.6 52.4L52.3 58.7'
        'M48.2 51.8L43.6 56.4M47.6 49.4L41.3 47.7M49.4 47.6L47.7 41.3M51.8 48.2L56.4 43.6"|path d="M21.9 54.5L25.3'
        ' 55.4M20.5 55.9L21.4 59.3M18.6 55.4L16.1 57.9M18.1 53.5L14.7 52.6M19.5 52.1L18.6 48.7M21.4 52.6L23.9 50.1"'
        '|path d="M50 26C50 19 54 14 61 12"|path d="M22 38L20 46"'),
    "counter": (  # a kitchen counter: worktop over a row of drawers and cupboard doors
        '<rect x="4" y="24" width="64" height="6" fill="#d0cfce"/><rect x="7" y="30" width="58" height="32" '
        'fill="#a57939"/><rect x="9" y="62" width="54" height="3" fill="#3f3f3f"/>',
        f'<path {_LINE} d="M4 24h64v6H4z"/><path {_LINE} d="M7 30v32h58V30"/><path {_LINE} d="M9 62v3h54v-3"/>'
        f'<path {_LINE} d="M7 38h58M26.3 30v32M45.6 30v32"/>'
        f'<path {_LINE} d="M14 34h5M33 34h5M53 34h5M22 45v6M30 45v6M50 45v6"/>',
    ),
    "counter with oven": _art(  # a white kitchen counter: a dark stone worktop, an oven built in, drawers
        [("#3f3f3f", 'rect x="2" y="22" width="68" height="5"'),
         ("#ffffff", 'rect x="5" y="27" width="62" height="33"'),
         ("#9b9b9a", 'rect x="7" y="60" width="58" height="4"'),
         ("#9b9b9a", 'rect x="24" y="30" width="24" height="27"'),
         ("#3f3f3f", 'rect x="28" y="39" width="16" height="12"')],
        'path d="M5 38H24M48 38H67M24 34H48M29 36h14M12 32h5M55 32h5M21 44v6M51 44v6M14.5 38V57"|path d="M26.5 32h0'
        'M30.5 32h0"'),
    "cabinet": (  # a wooden cupboard with two doors on short feet
        '<rect x="12" y="6" width="48" height="5" fill="#6a462f"/><rect x="14" y="11" width="44" height="49" '
        'fill="#a57939"/><rect x="16" y="60" width="5" height="4" fill="#3f3f3f"/><rect x="51" y="60" width="5" '
        'height="4" fill="#3f3f3f"/>',
        f'<path {_LINE} d="M12 6h48v5H12z"/><path {_LINE} d="M14 11v49h44V11"/><path {_LINE} d="M36 11v49"/>'
        f'<path {_LINE} d="M18 15h14v41H18zM40 15h14v41H40z"/><path {_LINE} d="M33 33v5M39 33v5"/>'
        f'<path {_LINE} d="M16 60v4h5v-4M51 60v4h5v-4"/>',
    ),
    "curtain": (  # a pair of drapes on a rod, tied back
        '<rect x="4" y="7" width="64" height="4" fill="#6a462f"/>'
        '<path fill="#d22f27" d="M7 11h22c-1 6-4 14-8 20 4 8 6 20 8 31H7z"/>'
        '<path fill="#d22f27" d="M65 11H43c1 6 4 14 8 20-4 8-6 20-8 31h22z"/>'
        '<rect x="16" y="28" width="8" height="4" rx="1" fill="#f1b31c"/><rect x="48" y="28" width="8" height="4" '
        'rx="1" fill="#f1b31c"/>',
        f'<path {_LINE} d="M4 7h64v4H4z"/><path {_LINE} d="M7 11h22c-1 6-4 14-8 20 4 8 6 20 8 31H7z"/>'
        f'<path {_LINE} d="M65 11H43c1 6 4 14 8 20-4 8-6 20-8 31h22z"/>'
        f'<path {_LINE} d="M16 28h8v4h-8zM48 28h8v4h-8z"/>'
        f'<path {_LINE} d="M13 11v17M19 11v17M13 32v30M19 32c1 10 1 20 2 30M59 11v17M53 11v17M59 32v30M53 32c-1 10-1 '
        f'20-2 30"/>',
    ),
    "bridge": (  # a stone arch bridge with a railing
        '<path fill="#d0cfce" d="M2 30h68v34H60c0-14-10-24-24-24S12 50 12 64H2z"/>'
        '<rect x="2" y="22" width="68" height="3" fill="#9b9b9a"/>'
        + "".join(f'<rect x="{x}" y="22" width="3" height="8" fill="#9b9b9a"/>' for x in (2, 18, 34.5, 51, 67)),
        f'<path {_LINE} d="M2 30h68v34H60c0-14-10-24-24-24S12 50 12 64H2z"/><path {_LINE} d="M2 35h68"/>'
        f'<path {_LINE} d="M2 30v-8h68v8M2 25h68"/><path {_LINE} d="M18 25v5M21 25v5M34.5 25v5M37.5 25v5M51 25v5M54 '
        f'25v5"/>',
    ),
    "hay bale": (  # a round bale of hay lying on its side: the rolled face in front
        '<path fill="#f1b31c" d="M30 18h18c10 0 16 10 16 22s-6 22-16 22H30z"/>'
        '<circle cx="30" cy="40" r="22" fill="#fcea2b"/>',
        f'<path {_LINE} d="M30 18h18c10 0 16 10 16 22s-6 22-16 22H30"/><circle {_LINE} cx="30" cy="40" r="22"/>'
        f'<path {_LINE} d="M30 40c0-2 2-3 4-2s3 4 1 6-6 2-8-1-1-8 3-9 10 1 11 6-1 11-6 13-13 1-15-5 0-15 6-17"/>'
        f'<path {_LINE} d="M40 24h12M44 34h14M42 48h14M40 56h10"/>',
    ),
    "square hay bale": _art(  # a rectangular bale of hay seen at an angle, two strings round it
        [("#fcea2b", 'path d="M4 30l12-10h52L56 30z"'), ("#f1b31c", 'path d="M4 30h52v32H4z"'),
         ("#e27022", 'path d="M56 30l12-10v32L56 62z"')],
        'path d="M18 30l12-10M18 30v32M42 30l12-10M42 30v32"|'
        'path d="M8 38l3-1M26 44l4-1M10 52l3 1M33 55l3-1M47 40l3 1M48 50l3-1M22 25l5-1M40 26l5-1M60 34l3-3M61 '
        '46l3-3"'),
    "stack of hay bales": _art(  # three square bales of hay stacked, two below and one on top, seen from the front
        [*(("#f1b31c", f'rect x="{x}" y="{y}" width="32" height="22" rx="1"') for x, y in
           ((4, 40), (36, 40), (20, 18)))],
        '|'.join(f'path d="M{x + 10} {y}v22M{x + 22} {y}v22"' for x, y in ((4, 40), (36, 40), (20, 18)))
        + '|path d="M8 46l3-1M19 52l-3 1M28 45l3 1M40 55l3-1M52 47l3-1M62 54l-3-1M24 24l3 1M34 30l3-1M46 25l3 1M'
          '26 34l3-1"'),
    "cage": (  # a round-topped birdcage: bars, base, hanging ring
        '<circle cx="36" cy="6" r="3" fill="#f1b31c"/>'
        '<path fill="#ffffff" d="M16 30c0-11 9-20 20-20s20 9 20 20v26H16z"/>'
        '<rect x="12" y="56" width="48" height="6" fill="#f1b31c"/><rect x="14" y="29" width="44" height="3" '
        'fill="#f1b31c"/>',
        f'<circle {_LINE} cx="36" cy="6" r="3"/><path {_LINE} d="M16 56V30c0-11 9-20 20-20s20 9 20 20v26"/>'
        f'<path {_LINE} d="M12 56h48v6H12z"/><path {_LINE} d="M14 29h44v3H14z"/>'
        f'<path {_LINE} d="M23 32v24M29.5 32v24M36 32v24M42.5 32v24M49 32v24"/>'
        f'<path {_LINE} d="M22 29c0-6 2-12 6-16M36 29V10M50 29c0-6-2-12-6-16"/>',
    ),
    "celery": (  # a bunch of celery: three ribbed stalks joined at the root, leafy tops
        '<path fill="#b1cc33" d="M28 66c-6-1-9-4-9-9l-4-33h8l5 33zM32 66c-2-1-3-3-3-6V20h9v40c0 3-1 5-4 6zM41 66c3-1 '
        '5-3 5-6l5-36h8l-4 33c0 5-4 8-14 9z"/>'
        '<path fill="#5c9e31" d="M18 26l-7-2 3-4-5-4 6-2-1-6 6 2 3-5 3 5 5-2-1 6 5 3-5 3 2 5zM33 22l-6-4 4-3-4-5 5-1 '
        '1-6 4 4 4-4 1 6 5 1-4 5 4 3-6 4zM55 26l-7-1 2-5-5-3 5-3-1-6 5 2 3-5 3 5 6-2-1 6 6 2-5 4 3 4z"/>',
        f'<path {_LINE} d="M15.1 25L19 57c0 5 3 8 9 9M23.2 25.5L28 57M29 19.5V60c0 3 1 5 3 6M38 21.5V60c0 3-1 5-4 6'
        f'M50.8 25.2L46 60c0 3-2 5-5 6M58.8 25.2L55 57c0 5-4 8-14 9"/><path {_LINE} d="M28 66h13"/>'
        f'<path {_LINE} d="M18 26l-7-2 3-4-5-4 6-2-1-6 6 2 3-5 3 5 5-2-1 6 5 3-5 3 2 5zM33 22l-6-4 4-3-4-5 5-1 1-6 4 '
        f'4 4-4 1 6 5 1-4 5 4 3-6 4zM55 26l-7-1 2-5-5-3 5-3-1-6 5 2 3-5 3 5 6-2-1 6 6 2-5 4 3 4z"/>'
        f'<path {_LINE} d="M33.5 26v34"/>',
    ),
    "celery stalk": _art(  # one stalk of celery lying on its side: the cut end on the left, leafy sprigs on the right
        [*(("#5c9e31", f'path transform="translate({x} {y}) scale(.7)" d="M18 26l-7-2 3-4-5-4 6-2-1-6 6 2 3-5 3 5 5-2'
                       f'-1 6 5 3-5 3 2 5z"') for x, y in ((39.6, 6.8), (45.6, 21.8), (42.6, 40.8))),
         ("#b1cc33", 'path d="M8 42c14-2 30-4 42-6l1 13c-12 2-28 4-42 6-4 0-6-3-6-6.5s1-6.5 5-6.5z"')],
        'path d="M8 42c-3 1-4 3.5-4 6.5s2 5.5 4 6.5c2-1 3-3.5 3-6.5s-1-5.5-3-6.5z"|path d="M12 46.5c13-2 26-3 38-5'
        'M12 51c13-1.5 26-3 38-5"|path d="M51 39l4-14M51 42l6-6M51 46l4 6"'),
    "toothpaste": (  # a tube of toothpaste with its cap, a striped worm of paste coming out
        '<rect x="4" y="24" width="6" height="24" fill="#d0cfce"/><path fill="#ffffff" d="M10 24l36 5v14l-36 5z"/>'
        '<path fill="#61b2e4" d="M10 32l36 2.5v3L10 40z"/><path fill="#ffffff" d="M46 29l6 4v6l-6 4z"/>'
        '<rect x="52" y="32" width="5" height="8" fill="#d22f27"/>'
        '<path fill="#ffffff" d="M57 33c6-1 10 1 10 5s-5 5-10 3v-3c4 1 6 0 6-1s-3-1-6-1z"/>',
        f'<path {_LINE} d="M4 24h6v24H4z"/><path {_LINE} d="M10 24l36 5v14l-36 5"/><path {_LINE} d="M10 32l36 2.5M10 '
        f'40l36-2.5"/><path {_LINE} d="M46 29l6 4v6l-6 4"/><path {_LINE} d="M52 32h5v8h-5z"/>'
        f'<path {_LINE} d="M57 33c6-1 10 1 10 5s-5 5-10 3"/><path {_LINE} d="M57 38c3 0 6 0 6-1"/>'
        f'<path {_LINE} d="M6 28v16"/>',
    ),
    "wagon": (  # a little red wagon: an open box bed on four wheels, a pull handle
        '<path fill="#d22f27" d="M8 26h46l-3 18H11z"/><rect x="6" y="24" width="50" height="4" fill="#ea5a47"/>'
        '<path fill="#3f3f3f" d="M52 38l10-16 2.6 1.6-10 16z"/><rect x="59" y="18" width="10" height="4" rx="2" '
        'fill="#3f3f3f"/><circle cx="18" cy="50" r="7" fill="#3f3f3f"/><circle cx="44" cy="50" r="7" '
        'fill="#3f3f3f"/><circle cx="18" cy="50" r="2.5" fill="#d0cfce"/><circle cx="44" cy="50" r="2.5" '
        'fill="#d0cfce"/>',
        f'<path {_LINE} d="M8 28l3 16h40l3-16"/><path {_LINE} d="M6 24h50v4H6z"/>'
        f'<path {_LINE} d="M52.5 38.5l10-16 2.1 1.3-10 16z"/>'
        f'<path {_LINE} d="M61 18h6c1 0 2 1 2 2s-1 2-2 2h-6c-1 0-2-1-2-2s1-2 2-2z"/>'
        f'<circle {_LINE} cx="18" cy="50" r="7"/><circle {_LINE} cx="44" cy="50" r="7"/>'
        f'<circle {_LINE} cx="18" cy="50" r="2.5"/><circle {_LINE} cx="44" cy="50" r="2.5"/>',
    ),
    "wooden wagon": _art(  # a wooden wagon: slatted stake sides on a chassis, four wheels, its handle down on the left
        [("#a57939", 'rect x="14" y="24" width="46" height="16"'),
         ("#6a462f", 'rect x="12" y="40" width="50" height="4"'),
         ("#3f3f3f", 'path d="M12.5 41L3 55.5L5.5 57L15 42.5z"'),
         ("#3f3f3f", 'rect x="0.5" y="55" width="8" height="3.5" rx="1.75"'),
         ("#3f3f3f", 'circle cx="22" cy="52" r="7"'), ("#d0cfce", 'circle cx="22" cy="52" r="2.5"'),
         ("#3f3f3f", 'circle cx="52" cy="52" r="7"'), ("#d0cfce", 'circle cx="52" cy="52" r="2.5"')],
        'path d="M14 29.5H60M14 35H60M22 24V40M37 24V40M52 24V40"'),
    "traffic cone": (  # an orange traffic cone with two white bands on a square foot
        '<path fill="#e27022" d="M32 8c0-1 1-2 2-2h4c1 0 2 1 2 2l11 48H21z"/>'
        '<path fill="#ffffff" d="M28 24h16l2 9H26zM24.4 40h23.2l2 9H22.4z"/><rect x="12" y="56" width="48" height="6" '
        'rx="1" fill="#e27022"/>',
        f'<path {_LINE} d="M21 56L32 8c0-1 1-2 2-2h4c1 0 2 1 2 2l11 48"/><path {_LINE} d="M28 24h16M26 33h20M24.4 '
        f'40h23.2M22.4 49h27.2"/>'
        f'<path {_LINE} d="M13 56h46c.6 0 1 .4 1 1v4c0 .6-.4 1-1 1H13c-.6 0-1-.4-1-1v-4c0-.6.4-1 1-1z"/>',
    ),
    "fallen traffic cone": _art(  # a traffic cone knocked over, lying on its side: three white bands, a black foot
        [("#e27022", 'path d="M33 10c1-2 5-2 6 0l13 42H20z"'),
         ("#ffffff", 'path d="M29.6 21h12.8l1.2 4H28.4zM26.5 31h19l1.2 4H25.3zM23.4 41h25.2l1.2 4H22.2z"'),
         ("#3f3f3f", 'rect x="13" y="52" width="46" height="6" rx="1"')],
        transform="rotate(-106 36 36)"),
    "street light": (  # a street lamp: a tall post, an arm curving over, the lamp hanging from it
        '<path fill="#3f3f3f" d="M15 62V17c0-8 6-13 14-13h17v6H29c-4 0-7 3-7 7v45z"/>'
        '<rect x="11" y="62" width="15" height="4" fill="#3f3f3f"/><path fill="#9b9b9a" d="M38 8h16l5 9H33z"/>'
        '<path fill="#fcea2b" d="M36 17h20c0 3.5-4.5 6-10 6s-10-2.5-10-6z"/>',
        f'<path {_LINE} d="M15 62V17c0-8 6-13 14-13h17v6H29c-4 0-7 3-7 7v45"/><path {_LINE} d="M11 62h15v4H11z"/>'
        f'<path {_LINE} d="M38 8h16l5 9H33z"/><path {_LINE} d="M36 17c0 3.5 4.5 6 10 6s10-2.5 10-6"/>',
    ),
    "pillow": (  # a plump pillow with its corners pulled out
        '<path fill="#ffffff" d="M8 20c9 3 47 3 56 0-3 9-3 23 0 32-9-3-47-3-56 0 3-9 3-23 0-32z"/>',
        f'<path {_LINE} d="M8 20c9 3 47 3 56 0-3 9-3 23 0 32-9-3-47-3-56 0 3-9 3-23 0-32z"/>'
        f'<path {_LINE} d="M14 26c4 2 7 5 8 8M58 26c-4 2-7 5-8 8M14 46c4-2 7-5 8-8M58 46c-4-2-7-5-8-8"/>',
    ),
    "sign": (  # a street sign: a green board with a white border and two lines of lettering, on a post
        '<rect x="33" y="30" width="6" height="32" fill="#9b9b9a"/><rect x="28" y="62" width="16" height="4" '
        'fill="#3f3f3f"/><rect x="10" y="8" width="52" height="24" rx="2" fill="#5c9e31"/>'
        '<rect x="20" y="15" width="32" height="3" fill="#ffffff"/><rect x="24" y="22" width="24" height="3" '
        'fill="#ffffff"/>',
        f'<rect {_LINE} x="10" y="8" width="52" height="24" rx="2"/><rect {_LINE} x="13" y="11" width="46" height="18" '
        f'rx="1"/><path {_LINE} d="M20 16.5h32M24 23.5h24"/><path {_LINE} d="M33 32v30M39 32v30"/>'
        f'<path {_LINE} d="M28 62h16v4H28z"/>',
    ),
    "table lamp": (  # a small lamp for a table: a shade on a short stem and a round foot
        '<path fill="#fcea2b" d="M24 12h24l8 22H16z"/><rect x="34" y="34" width="4" height="18" fill="#9b9b9a"/>'
        '<path fill="#3f3f3f" d="M24 60c0-5 5-8 12-8s12 3 12 8z"/>',
        f'<path {_LINE} d="M24 12h24l8 22H16z"/><path {_LINE} d="M34 34v18M38 34v18"/>'
        f'<path {_LINE} d="M24 60c0-5 5-8 12-8s12 3 12 8z"/>',
    ),
    "net": (  # a tennis net between two posts: white top band over a mesh
        '<rect x="4" y="22" width="6" height="42" fill="#3f3f3f"/><rect x="62" y="22" width="6" height="42" '
        'fill="#3f3f3f"/><rect x="10" y="28" width="52" height="22" fill="#ffffff"/><rect x="10" y="23" width="52" '
        'height="5" fill="#ffffff"/>',
        f'<path {_LINE} d="M4 64V22h6v42zM62 64V22h6v42z"/><path {_LINE} d="M10 23h52v5H10z"/>'
        f'<path {_LINE} d="M10 28v22h52V28"/><path {_LINE} d="M10 35.3h52M10 42.6h52"/>'
        + "".join(f'<path {_LINE} d="M{x} 28v22"/>' for x in (18.7, 27.3, 36, 44.7, 53.3)),
    ),
    "cutting board": (  # a wooden chopping board with a handle, seen from the front and a little above
        '<path fill="#6a462f" d="M4 44h50v2c0 2-1 3-3 3H7c-2 0-3-1-3-3z"/>'
        '<path fill="#a57939" d="M7 22h44c2 0 3 1 3 3v19H4V25c0-2 1-3 3-3z"/>'
        '<path fill="#a57939" d="M54 28h8c3 0 5 2 5 5v2c0 3-2 5-5 5h-8z"/>'
        '<circle cx="61" cy="34" r="2" fill="#ffffff"/>',
        f'<path {_LINE} d="M7 22h44c2 0 3 1 3 3v21c0 2-1 3-3 3H7c-2 0-3-1-3-3V25c0-2 1-3 3-3z"/>'
        f'<path {_LINE} d="M4 44h50"/>'
        f'<path {_LINE} d="M54 28h8c3 0 5 2 5 5v2c0 3-2 5-5 5h-8"/><circle {_LINE} cx="61" cy="34" r="2"/>'
        f'<path {_LINE} d="M12 29c8-1 18 1 26 0M16 36c8-1 16 1 24 0"/>',
    ),
    "flat cutting board": _art(  # a wooden board lying flat, seen from in front and above, a groove round it
        [("#6a462f", 'path d="M4 54h64v4c0 1.5-1 2.5-2.5 2.5h-59C5 60.5 4 59.5 4 58z"'),
         ("#a57939", 'path d="M14 36h44c2 0 3 1 3.6 2.6L68 54H4l6.4-15.4C11 37 12 36 14 36z"')],
        'path d="M16 39.5h40c1 0 1.8.6 2.2 1.6l3.8 9.4H10l3.8-9.4c.4-1 1.2-1.6 2.2-1.6z"|'
        'path d="M22 44c7-.6 14 .6 20 0M30 48c6-.5 12 .5 18 0"'),
    "license plate": (  # a car's number plate: "AB 123"
        '<rect x="4" y="22" width="64" height="28" rx="4" fill="#ffffff"/><rect x="7" y="25" width="7" height="22" '
        'rx="1" fill="#1e50a0"/>',
        f'<rect {_LINE} x="4" y="22" width="64" height="28" rx="4"/><path {_LINE} d="M14 25v22"/>'
        f'<path {_LINE} d="M18 43l3.5-14h1l3.5 14M19.5 38h5"/>'
        f'<path {_LINE} d="M29 29v14h4.5c2 0 3.5-1.5 3.5-3.5S35.5 36 33.5 36H29h4c1.8 0 3-1.3 3-3.5S34.8 29 '
        f'33 29z"/>'
        f'<path {_LINE} d="M43 31.5l3-2.5v14"/>'
        f'<path {_LINE} d="M50 31.5c.5-1.5 2-2.5 3.5-2.5 2 0 3.5 1.5 3.5 3.5 0 4-7 6.5-7 10.5h7"/>'
        f'<path {_LINE} d="M60 29h6l-3.5 5c2 0 3.5 1.5 3.5 4.5S64.5 43 62.5 43c-1.5 0-2.5-1-3-2"/>',
    ),
    "yellow license plate": _art(  # a square-ish number plate, yellow with a blue band and bolts: "XT 47"
        [("#fcea2b", 'rect x="6" y="18" width="60" height="34" rx="4"'),
         ("#1e50a0", 'path d="M6 26v-4c0-2.2 1.8-4 4-4h52c2.2 0 4 1.8 4 4v4z"'),
         *(("#ffffff", f'circle cx="{x}" cy="{y}" r="1.6"') for x, y in ((14, 22), (58, 22), (11, 47.5), (61, 47.5)))],
        'path d="M14 31l8 13M22 31l-8 13"|path d="M25 31h9M29.5 31v13"|'
        'path d="M41 31l-4 9h9M44 34v10"|path d="M50 31h8l-5 13"|path d="M26 22h20"'),
    "pram": (  # a baby carriage: a deep body with its hood up, a push handle, four wheels (two seen)
        '<path fill="#61b2e4" d="M10 30h38c0 10-8 16-19 16S10 40 10 30z"/>'
        '<path fill="#1e50a0" d="M10 30c0-10 7-18 18-18v18z"/>'
        '<path fill="#3f3f3f" d="M46.6 31.2l10-15 2.5 1.7-10 15zM20 44.5l3 .6-2.4 9-3-.6zM37 44.5l-3 .6 2.4 9 3-.6z"/>'
        '<rect x="54" y="12" width="10" height="4" rx="2" fill="#3f3f3f"/>'
        '<circle cx="18" cy="58" r="6" fill="#3f3f3f"/><circle cx="40" cy="58" r="6" fill="#3f3f3f"/>'
        '<circle cx="18" cy="58" r="2" fill="#d0cfce"/><circle cx="40" cy="58" r="2" fill="#d0cfce"/>',
        f'<path {_LINE} d="M10 30h38c0 10-8 16-19 16S10 40 10 30z"/><path {_LINE} d="M10 30c0-10 7-18 18-18v18"/>'
        f'<path {_LINE} d="M46.6 31.2l10-15 2.5 1.7-10 15M20 44.5l-2.4 9.5M23 45.1l-2.4 8.9M37 44.5l2.4 9.5M34 '
        f'45.1l2.4 8.9"/><path {_LINE} d="M56 12h6c1 0 2 1 2 2s-1 2-2 2h-6c-1 0-2-1-2-2s1-2 2-2z"/>'
        f'<circle {_LINE} cx="18" cy="58" r="6"/><circle {_LINE} cx="40" cy="58" r="6"/>'
        f'<circle {_LINE} cx="18" cy="58" r="2"/><circle {_LINE} cx="40" cy="58" r="2"/>',
    ),
    "folding pushchair": _art(  # a pushchair (stroller): a red seat slung on a folding frame, a small hood, four wheels
        [("#3f3f3f", 'path d="M46.6 55.6L56.6 11.6L59.4 12.4L49.4 56.4z"'),
         ("#3f3f3f", 'path d="M16.8 56.4L45 27L47 29L18.9 58.4z"'),
         ("#3f3f3f", 'rect x="53" y="8" width="10" height="4" rx="2"'),
         ("#ea5a47", 'path d="M44 22H53L49 42C48.5 44 47 45 45 45H30L23 53H18.5L27 40H44z"'),
         ("#d22f27", 'path d="M41 22C41 15 46 11 54 11L53 22z"'), ("#3f3f3f", 'circle cx="17" cy="58" r="5"'),
         ("#d0cfce", 'circle cx="17" cy="58" r="2"'), ("#3f3f3f", 'circle cx="49" cy="58" r="5"'),
         ("#d0cfce", 'circle cx="49" cy="58" r="2"')],
        'path d="M44 22L41 40"'),
    "urinal": (  # a wall-hung urinal: a tall white bowl, its basin, the flush pipe above
        '<rect x="33" y="3" width="6" height="8" fill="#9b9b9a"/><rect x="29" y="5" width="14" height="3" rx="1" '
        'fill="#9b9b9a"/>'
        '<path fill="#ffffff" d="M24 11h24c3 0 5 2 5 5v24c0 11-7 21-17 21s-17-10-17-21V16c0-3 2-5 5-5z"/>'
        '<path fill="#d0cfce" d="M28 30h16c1 0 2 1 2 2v6c0 7-4 13-10 13s-10-6-10-13v-6c0-1 1-2 2-2z"/>',
        f'<path {_LINE} d="M33 11V3h6v8"/><path {_LINE} d="M29 5h14v3H29z"/>'
        f'<path {_LINE} d="M24 11h24c3 0 5 2 5 5v24c0 11-7 21-17 21s-17-10-17-21V16c0-3 2-5 5-5z"/>'
        f'<path {_LINE} d="M28 30h16c1 0 2 1 2 2v6c0 7-4 13-10 13s-10-6-10-13v-6c0-1 1-2 2-2z"/>'
        f'<circle {_LINE} cx="36" cy="45" r="1.5"/>',
    ),
    "floor urinal": _art(  # a floor-standing stall urinal: a tall white shell to the floor, its flush valve
        [("#9b9b9a", 'rect x="34" y="4" width="4" height="6"'), ("#9b9b9a", 'path d="M39 4.5H47V7H39z"'),
         ("#9b9b9a", 'circle cx="36" cy="5" r="3.5"'),
         ("#ffffff", 'path d="M18 64V20C18 14 24 10 36 10S54 14 54 20V64z"'),
         ("#d0cfce", 'path d="M24 58V24C24 19 29 17 36 17S48 19 48 24V58z"'), ("#ffffff", 'path d="M16 58H56V64H16z"'),
         ("#9b9b9a", 'rect x="31" y="54" width="10" height="3"')],
        'path d="M34 54v3M38 54v3"|path d="M12 64h48"'),
    "branch": (  # a tree branch lying sideways: a bough forking into twigs, a few leaves
        '<path fill="#6a462f" d="M4 44c10-2 20-4 30-8l12-6 10-10 3 2-9 10 14-2v3l-17 4c-8 6-20 10-42 11z"/>'
        '<path fill="#5c9e31" d="M56 20c0-5 4-8 9-8 0 5-4 8-9 8zM64 29c3-4 7-4 8-3-2 4-5 5-8 3zM40 36c-1-5 1-9 6-10 '
        '1 5-2 9-6 10zM22 40c1-4 5-6 9-5-1 4-5 6-9 5z"/>',
        f'<path {_LINE} d="M4 44c10-2 20-4 30-8l12-6 10-10 3 2-9 10 14-2v3l-17 4c-8 6-20 10-42 11z"/>'
        f'<path {_LINE} d="M56 20c0-5 4-8 9-8 0 5-4 8-9 8zM64 29c3-4 7-4 8-3-2 4-5 5-8 3zM40 36c-1-5 1-9 6-10 1 5-2 '
        f'9-6 10zM22 40c1-4 5-6 9-5-1 4-5 6-9 5z"/>',
    ),
    "hedge": (  # a trimmed hedge: a long box of foliage with a bumpy top
        '<path fill="#5c9e31" d="M4 62V26c2-4 6-4 8-1 2-4 7-4 9 0 2-4 7-4 9 0 2-4 7-4 9 0 2-4 7-4 9 0 2-4 7-4 9 0 '
        '2-3 6-3 7 1v36z"/>',
        f'<path {_LINE} d="M4 62V26c2-4 6-4 8-1 2-4 7-4 9 0 2-4 7-4 9 0 2-4 7-4 9 0 2-4 7-4 9 0 2-4 7-4 9 0 2-3 6-3 '
        f'7 1v36z"/><path {_LINE} d="M10 36c2 0 3 1 4 2M24 44c2-1 4-1 5 1M40 34c2 0 3 1 4 2M54 46c2-1 4-1 5 1M16 '
        f'54c2-1 4-1 5 1M46 56c2-1 4-1 5 1"/>',
    ),
    "box hedge": _art(  # a clipped hedge seen at an angle: its front, its leafy top and its end
        [("#b1cc33", 'path d="M4 34l12-10' + "a2.2 2 0 0 1 4 0" * 13 + 'L56 34z"'),
         ("#5c9e31", 'path d="M4 34h52v28H4z"'),
         ("#3e8c2a", 'path d="M56 34l12-10' + "a2 2.2 0 0 1 0 4" * 7 + 'L56 62z"')],
        'path d="M10 42c2-1 4-1 5 1M24 50c2-1 4-1 5 1M38 40c2-1 4-1 5 1M46 54c2-1 4-1 5 1M12 56c2-1 4-1 5 1M30 '
        '58c1-1 3-1 4 0M58 40l3-2M60 50l3-2M20 30l4-1M40 29l4-1M54 27l4-1"'),
    "fireplace": (  # a brick fireplace: mantel shelf, opening with a fire, hearth
        '<rect x="6" y="14" width="60" height="6" fill="#6a462f"/><rect x="10" y="20" width="52" height="40" '
        'fill="#d22f27"/><path fill="#3f3f3f" d="M22 60V42c0-8 6-12 14-12s14 4 14 12v18z"/>'
        '<path fill="#f1b31c" d="M28 58c-2-6 2-9 4-14 2 4 2 6 4 7 1-4 3-7 2-11 5 4 8 10 6 18z"/>'
        '<rect x="4" y="60" width="64" height="4" fill="#9b9b9a"/>',
        f'<path {_LINE} d="M6 14h60v6H6z"/><path {_LINE} d="M10 20v40M62 20v40"/>'
        f'<path {_LINE} d="M22 60V42c0-8 6-12 14-12s14 4 14 12v18"/>'
        f'<path {_LINE} d="M28 58c-2-6 2-9 4-14 2 4 2 6 4 7 1-4 3-7 2-11 5 4 8 10 6 18z"/>'
        f'<path {_LINE} d="M4 60h64v4H4z"/><path {_LINE} d="M10 28h10M52 28h10M10 38h10M52 38h10M10 48h10M52 '
        f'48h10M15 20v8M57 20v8M15 38v10M57 38v10"/>',
    ),
    "stone fireplace": _art(  # a stone fireplace: a chimney breast, a wooden mantel beam, logs burning on the hearth
        [("#9b9b9a", 'path d="M22 2H50V22H64V62H8V22H22z"'), ("#a57939", 'rect x="6" y="22" width="60" height="5"'),
         ("#3f3f3f", 'rect x="18" y="36" width="36" height="26"'),
         ("#f1b31c", 'path d="M26 55c-2-7 3-10 5-16 2 4 3 7 5 8 1-4 4-8 3-13 6 5 9 12 7 21z"'),
         ("#6a462f", 'rect x="24" y="54" width="24" height="4" rx="2"'),
         ("#d0cfce", 'rect x="4" y="62" width="64" height="3"')],
        'path d="M36 2v6M28 8h16M30 8v7M42 8v7M24 15h24M36 15v7M12 32h6M54 32h6M12 44h6M54 44h6M15 27v5M57 27v5M15'
        ' 44v8M57 44v8M12 52h6M54 52h6M24 27v9M36 27v9M48 27v9M18 31h36"'),
    "dock": (  # a wooden dock (pier) over water: a plank deck on piles
        '<rect x="2" y="28" width="68" height="6" fill="#a57939"/>'
        + "".join(f'<rect x="{x}" y="34" width="5" height="26" fill="#6a462f"/>' for x in (8, 33.5, 59))
        + '<path fill="#92d3f5" d="M2 50c5-2 9-2 14 0s9 2 14 0 9-2 14 0 9 2 14 0 9-2 12 0v4H2z"/>',
        f'<path {_LINE} d="M2 28h68v6H2z"/><path {_LINE} d="M14 28v6M26 28v6M38 28v6M50 28v6M62 28v6"/>'
        + "".join(f'<path {_LINE} d="M{x} 34v26h5V34"/>' for x in (8, 33.5, 59))
        + f'<path {_LINE} d="M2 50c2-1 4-1 6-1M13 49c1 0 2 0 3 1 4 2 9 2 14 0 1-1 2-1 3-1M38.5 49c2 0 4 1 5.5 1M64 '
        f'50c2-1 4-2 6-1"/>',
    ),
    "stone quay": _art(  # a stone quay over water: a block wall with a capstone, a bollard, tyres hung as fenders
        [("#9b9b9a", 'rect x="2" y="30" width="68" height="22"'),
         ("#d0cfce", 'rect x="2" y="26" width="68" height="4"'), ("#3f3f3f", 'path d="M50 26V21H48V17H60V21H58V26z"'),
         ("#3f3f3f", 'circle cx="16" cy="38" r="4.5"'), ("#9b9b9a", 'circle cx="16" cy="38" r="1.5"'),
         ("#3f3f3f", 'circle cx="40" cy="38" r="4.5"'), ("#9b9b9a", 'circle cx="40" cy="38" r="1.5"'),
         ("#92d3f5", 'path d="M2 52c5-2 9-2 14 0s9 2 14 0 9-2 14 0 9 2 14 0 9-2 12 0v8H2z"')],
        'path d="M2 41H11.5M20.5 41H35.5M44.5 41H70M26 30V41M56 30V41M8 41V52M32 41V52M50 41V52M64 41V52"'),
    "silo": (  # a farm silo: a tall cylinder with a domed top, hoops and a ladder
        '<path fill="#d0cfce" d="M22 20c0-8 6-14 14-14s14 6 14 14z"/><rect x="22" y="20" width="28" height="44" '
        'fill="#ea5a47"/>',
        f'<path {_LINE} d="M22 20c0-8 6-14 14-14s14 6 14 14"/><path {_LINE} d="M22 20h28v44H22z"/>'
        f'<path {_LINE} d="M22 31h28M22 42h28M22 53h28"/><path {_LINE} d="M41 20v44M46 20v44M41 25h5M41 36h5M41 '
        f'47h5M41 58h5"/><path {_LINE} d="M16 64h40"/>',
    ),
    "grain bin": _art(  # a corrugated metal grain silo: a conical roof with a vent cap, a ladder, a door
        [("#d0cfce", 'rect x="16" y="24" width="40" height="40"'), ("#9b9b9a", 'path d="M12 24L33 10H39L60 24z"'),
         ("#9b9b9a", 'rect x="33" y="5" width="6" height="5"'),
         ("#9b9b9a", 'rect x="21" y="50" width="9" height="14"')],
        'path d="M16 30H56M16 36H56M16 42H56M30 48H56M30 54H56M30 60H56M16 48H21"|path d="M45 17V64M50 17V64M45 20h5'
        'M45 26h5M45 32h5M45 38h5M45 44h5M45 50h5M45 56h5M45 62h5"|path d="M10 64h52"'),
    "ramp": (  # a skateboard ramp: a curved quarter pipe on a wooden frame, a deck on top
        '<path fill="#a57939" d="M8 62c20 0 34-12 36-40h4v40z"/><rect x="44" y="18" width="20" height="4" '
        'fill="#6a462f"/><rect x="48" y="22" width="4" height="40" fill="#6a462f"/><rect x="60" y="22" width="4" '
        'height="40" fill="#6a462f"/>',
        f'<path {_LINE} d="M8 62c20 0 34-12 36-40h4v40z"/><path {_LINE} d="M44 18h20v4H44z"/>'
        f'<path {_LINE} d="M48 22v40M52 22v40M60 22v40M64 22v40M52 30l8 10M60 30l-8 10"/><path {_LINE} d="M4 62h64"/>',
    ),
    "kicker ramp": _art(  # a wooden launch ramp: a straight slope on a braced frame, a deck at its top
        [("#a57939", 'path d="M4 62L54 30h10v32z"'), ("#9b9b9a", 'path d="M2 60.5L53 28h11v4H54L4.5 64z"')],
        'path d="M20 52v10M36 42v10M54 32v30M36 52l18-10M20 62l16-10M36 62l18-20"'),
    "hurdle": (  # an athletics hurdle: a striped top bar on two uprights with feet
        '<rect x="10" y="22" width="52" height="8" fill="#ffffff"/><rect x="18" y="22" width="9" height="8" '
        'fill="#d22f27"/><rect x="45" y="22" width="9" height="8" fill="#d22f27"/><rect x="31.5" y="22" width="9" '
        'height="8" fill="#d22f27"/><rect x="12" y="30" width="4" height="30" fill="#9b9b9a"/><rect x="56" y="30" '
        'width="4" height="30" fill="#9b9b9a"/>',
        f'<path {_LINE} d="M10 22h52v8H10z"/><path {_LINE} d="M18 22v8M27 22v8M31.5 22v8M40.5 22v8M45 22v8M54 22v8"/>'
        f'<path {_LINE} d="M12 30v30h4V30M56 30v30h4V30"/><path {_LINE} d="M6 60h16M50 60h16"/>',
    ),
    "show jumping fence": _art(  # a show jumping fence: two striped poles between white wings
        [("#ffffff", 'path d="M4 62V18l4-4 4 4v44z"'), ("#ffffff", 'path d="M60 62V18l4-4 4 4v44z"'),
         ("#ffffff", 'path d="M12 22h48v5H12z"'), ("#ffffff", 'path d="M12 38h48v5H12z"'),
         *(("#d22f27", f'path d="M{x} 22h8v5h-8z"') for x in (16, 32, 48)),
         *(("#1e50a0", f'path d="M{x} 38h8v5h-8z"') for x in (16, 32, 48))],
        'path d="M8 22v36M64 22v36"|path d="M1 62h14M57 62h14"'),
    "salad": (  # a bowl of salad: lettuce leaves standing up, a tomato slice
        '<path fill="#5c9e31" d="M12 36c-3-7 0-14 7-17 3 7 0 13-7 17zM22 36c0-9 5-15 12-17 1 8-4 14-12 17z'
        'M50 36c0-9-5-15-12-17-1 8 4 14 12 17zM60 36c3-7 0-14-7-17-3 7 0 13 7 17z"/>'
        '<circle cx="36" cy="31" r="4.5" fill="#d22f27"/>'
        '<path fill="#ffffff" d="M6 36h60c0 14-13 24-30 24S6 50 6 36z"/>',
        f'<path {_LINE} d="M12 36c-3-7 0-14 7-17 3 7 0 13-7 17zM22 36c0-9 5-15 12-17 1 8-4 14-12 17zM50 36c0-9-5-15-12'
        f'-17-1 8 4 14 12 17zM60 36c3-7 0-14-7-17-3 7 0 13 7 17z"/>'
        f'<path {_LINE} d="M12 36l6-14M22 36l10-15M50 36L40 21M60 36l-6-14"/>'
        f'<circle {_LINE} cx="36" cy="31" r="4.5"/><path {_LINE} d="M36 28v6M33 31h6"/>'
        f'<path {_LINE} d="M6 36h60c0 14-13 24-30 24S6 50 6 36z"/>',
    ),
    "salad on a plate": _art(  # a salad on a plate seen from above at a slant: lettuce, tomato and cucumber slices
        [("#ffffff", 'ellipse cx="36" cy="46" rx="33" ry="18"'),
         ("#5c9e31", _frilled_ellipse(36, 44, 25, 12, 8, 0.14)),
         *((fill, f'ellipse cx="{x}" cy="{y}" rx="{rx}" ry="{ry}"') for fill, x, y, rx, ry in
           (("#d22f27", 24, 41, 7, 4.5), ("#b1cc33", 38, 37, 6, 4), ("#d22f27", 48, 46, 7, 4.5),
            ("#b1cc33", 33, 49, 6, 4)))],
        'path d="M8 50c6 8 18 12 28 12s22-4 28-12"|ellipse cx="38" cy="37" rx="3" ry="1.8"|'
        'ellipse cx="33" cy="49" rx="3" ry="1.8"|path d="M13 45l5 .5M59 41l-5 1.5M29 33l2 2.5M47 35l-2 2.5M22 52l3-2'
        'M47 54l-2-2.5"'),
    # --- second pictures of food, plants and things outside COCO that had one picture (the issue's "a second
    # picture for every label that has one"): apple tree, bouquet, cheese, doll, mango, olive, pottery, rainbow,
    # rope, sandbox and spaghetti (celery, cutting board, hay bale, hedge, hurdle, license plate, ramp, salad and
    # traffic cone have theirs after their first); and the money's third, a bundle of banknotes
    "apple tree": _art(  # an apple tree: a bumpy round crown with big red apples on a forked trunk
        [("#5c9e31", 'path d="M12 34a9 9 0 0 1 3-15a11 11 0 0 1 15-11a11 11 0 0 1 14 0a11 11 0 0 1 15 11'
                     'a9 9 0 0 1 1 16a10 10 0 0 1-13 8a11 11 0 0 1-18 0a10 10 0 0 1-17-9z"'),
         *(("#d22f27", f'circle cx="{x}" cy="{y}" r="3.2"') for x, y in
           ((22, 22), (36, 15), (50, 21), (29, 33), (45, 36), (56, 31), (18, 36)))],
        'path d="M31 64l2-18M41 64l-2-18M36 48l-5-7M36 48l5-6"|path d="M26 64h20"|'
        'path d="M22 18.8v-2M36 11.8v-2M50 17.8v-2"',
        fills=(("#a57939", 'path d="M31 64l2-20h6l2 20z"'),)),
    "wrapped bouquet": _art(  # a bouquet of roses in a paper cone, tied with a ribbon
        [("#5c9e31", 'path d="M20 29C14 27 9 22 7 15c7 0 12 4 15 12z"'),
         ("#5c9e31", 'path d="M52 29c6-2 11-7 13-14-7 0-12 4-15 12z"'),
         *((fill, f'circle cx="{x}" cy="{y}" r="6"') for fill, x, y in
           (("#ea5a47", 31, 12), ("#fcea2b", 43, 12), ("#d22f27", 25, 23), ("#ffffff", 37, 23), ("#d22f27", 49, 23))),
         ("#61b2e4", 'path d="M16 29h40L40 66h-8z"'),
         ("#1e50a0", 'path d="M22.5 44h27l-1.7 4H24.2z"')],
        '|'.join(f'path d="M{x - 2} {y}c0-2 2-3 3-2s1 3-1 4-4 0-4-2 2-5 5-4"' for x, y in
                 ((31, 12), (43, 12), (25, 23), (37, 23), (49, 23)))
        + '|path d="M33 48l-3 6M39 48l3 6"'),
    "cheese wheel": _art(  # a round cheese with a wedge cut out of its front: holes in the cut faces
        [("#f1b31c", 'path d="M36 30L55.3 39.2A30 12 0 1 0 25.7 41.3z"'),
         ("#f1b31c", 'path d="M6 30v18A30 12 0 0 0 25.7 59.3V41.3A30 12 0 0 1 6 30z"'),
         ("#f1b31c", 'path d="M55.3 57.2A30 12 0 0 0 66 48V30A30 12 0 0 1 55.3 39.2z"'),
         ("#fcea2b", 'path d="M36 30l19.3 9.2v18L36 48z"'),
         ("#fcea2b", 'path d="M36 30l-10.3 11.3v18L36 48z"'),
         *(("#f1b31c", f'circle cx="{x}" cy="{y}" r="{r}"') for x, y, r in
           ((45, 42, 2.2), (51, 47, 1.8), (41, 39, 1.3), (31, 43, 1.8), (29, 50, 1.3)))]),
    "rag doll": _art(  # a rag doll standing: yarn hair in bunches, a red dress, striped legs
        [("#6a462f", 'circle cx="22" cy="15" r="5"'), ("#6a462f", 'circle cx="50" cy="15" r="5"'),
         ("#fadcbc", 'path d="M30 33c-6 2-10 7-12 13 0 2 2 3 4 2 2-4 5-8 8-10z"'),
         ("#fadcbc", 'path d="M42 33c6 2 10 7 12 13 0 2-2 3-4 2-2-4-5-8-8-10z"'),
         ("#ffffff", 'path d="M30 52h5v10h-5zM37 52h5v10h-5z"'),
         ("#3f3f3f", 'path d="M28 61h7v4h-7zM37 61h7v4h-7z"'),
         ("#d22f27", 'path d="M31 29h10l11 24H20z"'),
         ("#fadcbc", 'circle cx="36" cy="18" r="11"'),
         ("#6a462f", 'path d="M25 17c0-7 5-11 11-11s11 4 11 11c-4-1-8-4-10-7-2 3-7 6-12 7z"')],
        'circle cx="32" cy="19" r="1"|circle cx="40" cy="19" r="1"|path d="M33 23c2 1.5 4 1.5 6 0"|'
        'path d="M30 55h5M37 55h5M30 58h5M37 58h5"|path d="M28 40h16"'),
    "cubed mango": _art(  # half a mango cut into cubes and turned out on its skin
        [("#5c9e31", 'path d="M6 46c2 10 14 16 30 16s28-6 30-16z"'),
         ("#d22f27", 'path d="M42 61.4c12-1.4 21-6.4 24-15.4H52z"'),
         ("#e27022", 'path d="M6 46c0-18 13-32 30-32s30 14 30 32z"'),
         *(("#f1b31c", f'rect x="{x}" y="{y}" width="8.5" height="8.5" rx="2"') for x, y in
           [*((x, 38) for x in (8.5, 18, 27.5, 37, 46.5, 56)), *((x, 28.5) for x in (12, 22, 32, 42, 52)),
            *((x, 19) for x in (21, 31, 41))])]),
    "olive sprig": _art(  # a sprig of an olive tree: narrow leaves and three black olives
        [("#6a462f", 'path d="M7.35 65.48L29.34 45.48L49.33 27.49L67.33 11.49A2 2 0 0 0 64.67 8.51L46.67 24.51'
                     'L26.66 42.52L4.65 62.52A2 2 0 0 0 7.35 65.48z"'),  # a twig 4 wide (_limb)
         *(("#5c9e31", f'path transform="translate({x} {y}) rotate({a})" d="M0 0c4-3.5 13-3.5 17 0-4 3.5-13 3.5-17 0z"')
           for x, y, a in ((17, 54, -80), (37, 36, -95), (56, 18, -110), (42, 31, 20))),
         *(("#3f3f3f", f'ellipse cx="{x}" cy="{y}" rx="6" ry="7.5" transform="rotate(-20 {x} {y})"')
           for x, y in ((26, 58), (46, 48), (62, 32)))],
        'path d="M23 47l2 4M43 29l2 12M58 19l3 6"|'
        + '|'.join(f'path d="M{x - 2} {y - 3}c0-1 1-2 2-2"' for x, y in ((26, 58), (46, 48), (62, 32)))),
    "jar and bowl": _art(  # pottery: a tall terracotta jar with a zigzag band and a glazed blue bowl
        [("#e27022", 'path d="M14 10h12v4c0 2 1 3 3 5 4 4 6 9 6 15 0 10-4 19-7 28H12C9 53 5 44 5 34c0-6 2-11 6-15 2-2 '
                     '3-3 3-5z"'),
         ("#a57939", 'path d="M12 8h16v4H12z"'),
         ("#61b2e4", 'path d="M37 44h32c0 10-7 18-16 18S37 54 37 44z"'),
         ("#1e50a0", 'ellipse cx="53" cy="44" rx="16" ry="3"')],
        'path d="M7 28h26M6 40h28M8 34l4-5 4 5 4-5 4 5 4-5 4 5"|path d="M42 52c3-2 5 2 8 0s5 2 8 0 5 2 8 0"'),
    "rainbow arch": _art(  # a whole rainbow: five bands in a half circle
        [(fill, f'path d="M{36 - r} 60A{r} {r} 0 0 1 {36 + r} 60h-4.4A{r - 4.4:.1f} {r - 4.4:.1f} 0 0 0 '
                f'{36 - r + 4.4:.1f} 60z"') for fill, r in
         (("#d22f27", 34), ("#f1b31c", 29.6), ("#fcea2b", 25.2), ("#5c9e31", 20.8), ("#61b2e4", 16.4))]),
    "coil of rope": _art(  # a rope coiled flat on the ground, its loose end trailing out
        [("#debb90", _ROPE)], "|".join(_ROPE_TWISTS)),
    "wooden sandbox": _art(  # a square wooden sandbox seen from in front and above: sand, a bucket and a spade
        [("#a57939", 'path fill-rule="evenodd" d="M14 30h44l10 16H4zM18 33l-8 10h52l-8-10z"'),
         ("#6a462f", 'path d="M4 46h64v12H4z"'),
         ("#f1b31c", 'path d="M18 33h36l8 10H10z"'),
         ("#d22f27", 'path d="M42 35h10l-1.5 8h-7z"'), ("#3f3f3f", 'ellipse cx="47" cy="35" rx="5" ry="1.4"'),
         ("#61b2e4", 'path d="M22 37h6l-.5 4-2.5 2.5-2.5-2.5z"')],
        'path d="M42 35c0-6 10-6 10 0"|path d="M25 37l-3-11M19 26h6"|path d="M4 52h64"|'
        'path d="M16 40l3-1M33 36l3 1M36 41l3-1M56 39l2 1"'),
    "plate of spaghetti": _art(  # spaghetti and meatballs heaped on a plate, seen from the side
        [("#fcea2b", 'path d="M12 54C10 40 20 26 36 26s26 14 24 28c-8 4-40 4-48 0z"'),
         ("#d22f27", 'path d="M21 36c4-8 26-10 31-1 2 4-1 6-4 5-3 3-8 1-10 3-4 1-8-1-10-2-4 1-8-1-7-5z"'),
         *(("#6a462f", f'circle cx="{x}" cy="{y}" r="{r}"') for x, y, r in ((29, 33, 4.5), (42, 31, 4.5),
                                                                             (36, 39, 4)))],
        'path d="M12 49.5A33 8 0 1 0 60 49.5"|path d="M14 44c6-4 10 3 16-1s10 3 16-1 8 3 12 0M16 50c6-3 10 3 16 0'
        's10 3 16 0 8 2 10 0M20 38c2 1 3 2 4 4"|path d="M27 31.5c1-1 2-1.5 3-1.5M40 29.5c1-1 2-1.5 3-1.5"',
        fills=(("#ffffff", 'ellipse cx="36" cy="55" rx="33" ry="8"'),)),
    "bundle of banknotes": _art(  # a thick bundle of green banknotes seen at an angle, a paper band round it
        [("#b1cc33", 'path d="M6 36l14-12h46L52 36z"'), ("#5c9e31", 'path d="M6 36h46v18H6z"'),
         ("#3e8c2a", 'path d="M52 36l14-12v18L52 54z"'),
         ("#fcea2b", 'path d="M22 36l14-12h7L29 36zM22 36h7v18h-7z"')],
        'ellipse cx="47" cy="30" rx="5" ry="2.6"|path d="M6 40.5h16M29 40.5h23M6 45h16M29 45h23M6 49.5h16M29 49.5h23'
        'M52 40.5l14-12M52 45l14-12M52 49.5l14-12"|path d="M13 33.5l4-3"'),
    "tunnel": (  # a tunnel mouth in a hillside: a stone-framed arch
        '<path fill="#5c9e31" d="M2 64V40c8-16 20-26 34-26s26 10 34 26v24z"/>'
        '<path fill="#d0cfce" d="M16 64V42c0-11 9-20 20-20s20 9 20 20v22z"/>'
        '<path fill="#3f3f3f" d="M22 64V42c0-8 6-14 14-14s14 6 14 14v22z"/>',
        f'<path {_LINE} d="M2 40c8-16 20-26 34-26s26 10 34 26"/>'
        f'<path {_LINE} d="M16 64V42c0-11 9-20 20-20s20 9 20 20v22"/>'
        f'<path {_LINE} d="M22 64V42c0-8 6-14 14-14s14 6 14 14v22"/><path {_LINE} d="M2 64h68"/>',
    ),
    "mountain tunnel": _art(  # a road tunnel into a rocky mountain: a stone portal, the road running in
        [("#9b9b9a", 'path d="M2 64L12 36L22 28L34 10L46 22L56 26L70 48V64z"'),
         ("#d0cfce", 'path d="M18 64V44C18 33 26 26 36 26S54 33 54 44V64z"'),
         ("#3f3f3f", 'path d="M24 64V44C24 37 29 32 36 32S48 37 48 44V64z"'),
         ("#6a462f", 'path d="M30 56H42L46 64H26z"')],
        'path d="M36 57v2M36 61v2"|path d="M18 44h6M48 44h6M21 33l5 4M51 33l-5 4M36 26v6"|path d="M28 18l3 3M56'
        ' 40l4-3M10 52l4-2"'),
    # --- second pictures of vehicles, buildings and fixtures that had one (OpenMoji's or the Abstract Scenes'):
    # the vehicles in profile with their front on the left, as OpenMoji's are ---
    "box ambulance": _art(  # a box ambulance: cab on the left, a tall box body behind, a red stripe and cross
        [("#ffffff", 'path d="M26 16H66a2 2 0 0 1 2 2V54H62.5A7.5 7.5 0 0 0 47.5 54H24.5A7.5 7.5 0 0 0 9.5 54H6V40L14'
                 ' 26H26z"'), ("#61b2e4", 'rect x="28" y="12" width="6" height="4"'),
         ("#92d3f5", 'path d="M15 29H23V37H11z"'), ("#d22f27", 'path d="M6 44H68V48H6z"'),
         ("#d22f27", 'path d="M44 22h6v6h6v6h-6v6h-6v-6h-6v-6h6z"'), ("#fcea2b", 'path d="M6 40H9V43H6z"'),
         ("#3f3f3f", 'circle cx="17" cy="55" r="6"'), ("#d0cfce", 'circle cx="17" cy="55" r="2.5"'),
         ("#3f3f3f", 'circle cx="55" cy="55" r="6"'), ("#d0cfce", 'circle cx="55" cy="55" r="2.5"')],
        'path d="M26 26V44M26 48V54"|path d="M29 32h2"'),
    "ladder fire engine": _art(  # a fire engine from the side, its ladder raised, cab on the left
        [("#d0cfce", 'path d="M28 21H36L68 5H60z"'), ("#3f3f3f", 'rect x="27" y="21" width="10" height="5"'),
         ("#d22f27", 'path d="M4 52V38L9 26H68V52H60.5A7.5 7.5 0 0 0 45.5 52H23.5A7.5 7.5 0 0 0 8.5 52z"'),
         ("#61b2e4", 'rect x="13" y="22" width="6" height="4"'), ("#92d3f5", 'path d="M12 29H21V36H9.2z"'),
         ("#9b9b9a", 'rect x="28" y="30" width="16" height="9"'),
         ("#9b9b9a", 'rect x="48" y="30" width="16" height="9"'), ("#3f3f3f", 'circle cx="16" cy="53" r="6"'),
         ("#d0cfce", 'circle cx="16" cy="53" r="2.5"'), ("#3f3f3f", 'circle cx="53" cy="53" r="6"'),
         ("#d0cfce", 'circle cx="53" cy="53" r="2.5"')],
        'path d="M24 26V52"|path d="M52 9h8M44 13h8M36 17h8"'),
    "loader tractor": _art(  # a red tractor with a front loader, its bucket raised, cab on the right
        [("#3f3f3f", 'rect x="32" y="9" width="35" height="3"'),
         ("#d22f27", 'path d="M34 12H65V50A15 15 0 0 0 35 50H34z"'),
         ("#92d3f5", 'rect x="38" y="15" width="22" height="14"'), ("#d22f27", 'path d="M12 36H34V47H12z"'),
         ("#3f3f3f", 'rect x="25" y="26" width="3" height="10"'),
         ("#f1b31c", 'path d="M34 18L6 27.5V46H10V30.5L34 22.5z"'), ("#9b9b9a", 'path d="M2 46H14L12 57H4z"'),
         ("#3f3f3f", 'circle cx="50" cy="50" r="13"'), ("#f1b31c", 'circle cx="50" cy="50" r="5.5"'),
         ("#3f3f3f", 'circle cx="22" cy="56" r="7.5"'), ("#f1b31c", 'circle cx="22" cy="56" r="3"')],
        'path d="M15 39v5M18 39v5"'),
    "ride-on mower": _art(  # a ride-on lawn mower: bonnet on the left, a seat and steering wheel, cutting deck
        [("#3f3f3f", 'path d="M22 50H42V55C42 57 40 58 38 58H26C24 58 22 57 22 55z"'),
         ("#5c9e31", 'path d="M6 50V44C6 40 9 38 13 38H36L40 44H64V50H61.7A10.5 10.5 0 0 0 42.3 50z"'),
         ("#3f3f3f", 'path d="M42 44C42 41 43 40 46 40H52L50 28H54C55 28 56 29 56 30L58 44z"'),
         ("#3f3f3f", 'path d="M30 38L27.5 29H30L32.5 38z"'),
         ("#3f3f3f", 'path d="M22 30.5L34 26.5L34.8 28.8L22.8 32.8z"'), ("#3f3f3f", 'circle cx="52" cy="54" r="9"'),
         ("#f1b31c", 'circle cx="52" cy="54" r="3.5"'), ("#3f3f3f", 'circle cx="15" cy="58" r="5.5"'),
         ("#f1b31c", 'circle cx="15" cy="58" r="2"')],
        'path d="M10 42h6"'),
    "hospital with wings": _art(  # a wide hospital: a central block with a red cross, two wings, an entrance canopy
        [("#ffffff", 'rect x="4" y="26" width="20" height="38"'),
         ("#ffffff", 'rect x="48" y="26" width="20" height="38"'),
         ("#ffffff", 'rect x="24" y="8" width="24" height="56"'),
         ("#d22f27", 'path d="M33 12h6v5h5v6h-5v5h-6v-5h-5v-6h5z"'),
         ("#92d3f5", 'rect x="8" y="31" width="4" height="6"'), ("#92d3f5", 'rect x="16" y="31" width="4" height="6"'),
         ("#92d3f5", 'rect x="8" y="42" width="4" height="6"'), ("#92d3f5", 'rect x="16" y="42" width="4" height="6"'),
         ("#92d3f5", 'rect x="52" y="31" width="4" height="6"'), ("#92d3f5", 'rect x="60" y="31" width="4" height="6"'),
         ("#92d3f5", 'rect x="52" y="42" width="4" height="6"'), ("#92d3f5", 'rect x="60" y="42" width="4" height="6"'),
         ("#92d3f5", 'rect x="28" y="33" width="4" height="6"'), ("#92d3f5", 'rect x="40" y="33" width="4" height="6"'),
         ("#92d3f5", 'rect x="30" y="50" width="12" height="14"'),
         ("#d22f27", 'rect x="26" y="46" width="20" height="4"')],
        'path d="M36 50v14"|path d="M8 56h12M52 56h12"'),
    "hotel tower": _art(  # a tall hotel: rows of windows, a vertical HOTEL sign, an awning over the door
        [("#e27022", 'rect x="8" y="6" width="44" height="58"'), ("#92d3f5", 'rect x="13" y="11" width="6" height="6"'),
         ("#92d3f5", 'rect x="24" y="11" width="6" height="6"'), ("#92d3f5", 'rect x="35" y="11" width="6" height="6"'),
         ("#92d3f5", 'rect x="13" y="21" width="6" height="6"'), ("#92d3f5", 'rect x="24" y="21" width="6" height="6"'),
         ("#92d3f5", 'rect x="35" y="21" width="6" height="6"'), ("#92d3f5", 'rect x="13" y="31" width="6" height="6"'),
         ("#92d3f5", 'rect x="24" y="31" width="6" height="6"'), ("#92d3f5", 'rect x="35" y="31" width="6" height="6"'),
         ("#92d3f5", 'rect x="13" y="41" width="6" height="6"'), ("#92d3f5", 'rect x="24" y="41" width="6" height="6"'),
         ("#92d3f5", 'rect x="35" y="41" width="6" height="6"'),
         ("#92d3f5", 'rect x="22" y="52" width="16" height="12"'), ("#d22f27", 'path d="M18 47H42L44 52H16z"'),
         ("#fcea2b", 'rect x="52" y="10" width="12" height="38"')],
        'path d="M30 52v12"|path d="M55 13v5M61 13v5M55 15.5h6"|path d="M58 20c-1.7 0-3 1.1-3 2.5s1.3 2.5 3 2.5 3-1.1'
        ' 3-2.5-1.3-2.5-3-2.5z"|path d="M55 27h6M58 27v5"|path d="M61 34h-6v5h6M55 36.5h4.5"|path d="M55 41v5h6"'),
    "schoolhouse": _art(  # a little red schoolhouse: gable roof, a bell tower on the ridge, windows, a door
        [("#ffffff", 'path d="M31 8H41V19H31z"'), ("#6a462f", 'path d="M29 8L36 2L43 8z"'),
         ("#f1b31c", 'path d="M33.5 16c0-3 1-5 2.5-5s2.5 2 2.5 5z"'),
         ("#d22f27", 'rect x="10" y="34" width="52" height="30"'), ("#6a462f", 'path d="M5 36L36 16L67 36z"'),
         ("#92d3f5", 'rect x="15" y="40" width="6" height="10"'),
         ("#92d3f5", 'rect x="25" y="40" width="6" height="10"'),
         ("#92d3f5", 'rect x="41" y="40" width="6" height="10"'),
         ("#92d3f5", 'rect x="51" y="40" width="6" height="10"'),
         ("#6a462f", 'rect x="31" y="48" width="10" height="16"'), ("#ffffff", 'circle cx="36" cy="28" r="4"')],
        'path d="M36 26v2h1.5"|path d="M15 45h6M25 45h6M41 45h6M51 45h6"'),
    "tiered fountain": _art(  # a two-tier stone fountain: a wide basin, a pedestal, an upper bowl, water falling
        [("#92d3f5", 'path d="M36 8C44 8 50 16 51 30H48C47 20 42 13 36 13S25 20 24 30H21C22 16 28 8 36 8z"'),
         ("#92d3f5", 'path d="M19 33C14 38 12 44 12 52H16C16 45 18 40 22 35z"'),
         ("#92d3f5", 'path d="M53 33C58 38 60 44 60 52H56C56 45 54 40 50 35z"'),
         ("#9b9b9a", 'rect x="33" y="38" width="6" height="14"'),
         ("#9b9b9a", 'rect x="34" y="18" width="4" height="12"'),
         ("#d0cfce", 'path d="M18 30H54C54 35 47 39 36 39S18 35 18 30z"'), ("#61b2e4", 'path d="M8 52H64V55H8z"'),
         ("#d0cfce", 'path d="M6 55H66V59C66 61 64 62 62 62H10C8 62 6 61 6 59z"')],
        'path d="M26 34h2M44 34h2"'),
    "bus shelter": _art(  # a bus shelter: a roof on posts, a glass back, a bench, the stop's sign on its post
        [("#92d3f5", 'rect x="11" y="18" width="38" height="34"'),
         ("#1e50a0", 'rect x="4" y="14" width="50" height="4"'), ("#9b9b9a", 'rect x="8" y="18" width="3" height="46"'),
         ("#9b9b9a", 'rect x="49" y="18" width="3" height="46"'),
         ("#a57939", 'rect x="14" y="42" width="32" height="3"'),
         ("#3f3f3f", 'rect x="17" y="45" width="2.5" height="19"'),
         ("#3f3f3f", 'rect x="40.5" y="45" width="2.5" height="19"'),
         ("#9b9b9a", 'rect x="60" y="19" width="2.5" height="45"'), ("#fcea2b", 'circle cx="61.25" cy="13" r="7"')],
        'path d="M58.5 10v6M64 10v6M58.5 13h5.5"|path d="M14 24l6-4M14 30l10-7"|path d="M5 64h60"'),
    "trolley barbecue": _art(  # a trolley barbecue: an open firebox with its grate on top, side shelves, on wheels
        [("#3f3f3f", 'path d="M12 30H60L55 47H17z"'), ("#9b9b9a", 'rect x="10" y="25" width="52" height="5"'),
         ("#a57939", 'rect x="2" y="27" width="8" height="3"'), ("#a57939", 'rect x="62" y="27" width="8" height="3"'),
         ("#e27022", 'path d="M12 30H60L58.8 34H13.2z"'),
         ("#3f3f3f", 'rect x="20" y="47" width="3" height="9"'), ("#3f3f3f", 'rect x="49" y="47" width="3" height="9"'),
         ("#a57939", 'rect x="17" y="50" width="38" height="3"'), ("#3f3f3f", 'circle cx="21.5" cy="59" r="3.5"'),
         ("#3f3f3f", 'circle cx="50.5" cy="59" r="3.5"')],
        'path d="M16 25v5M22 25v5M28 25v5M34 25v5M40 25v5M46 25v5M52 25v5M58 25v5"|path d="M30 40h12"'),
    # --- second pictures for the "Scene fidelity" issue: COCO categories that had one picture only ---
    "bicycle": _art(  # a bicycle from the side, front wheel, fork and handlebar on the left
        [("#3f3f3f", 'circle cx="16" cy="46" r="12"'), ("#d0cfce", 'circle cx="16" cy="46" r="8"'),
         ("#3f3f3f", 'circle cx="56" cy="46" r="12"'), ("#d0cfce", 'circle cx="56" cy="46" r="8"'),
         ("#3f3f3f", 'path d="M36 22h10c1 0 2 1 2 2s-1 2-2 2H38c-1 0-2-1-2-2z"')],
        'path d="M56 46L35 46L40 26L56 46M35 46L21 29L40 28M21 29L16 46M21 29l2-7M17 20l6 2 5-2"|'
        'circle cx="35" cy="46" r="3"|path d="M35 46l3 5"'),
    "motorcycle": _art(  # a motorcycle from the side, front wheel and headlight on the left
        [("#3f3f3f", 'circle cx="15" cy="49" r="11"'), ("#9b9b9a", 'circle cx="15" cy="49" r="4"'),
         ("#3f3f3f", 'circle cx="57" cy="49" r="11"'), ("#9b9b9a", 'circle cx="57" cy="49" r="4"'),
         ("#9b9b9a", 'path d="M30 37h14v12H30z"'),
         ("#d0cfce", 'path d="M38 48h20c1.5 0 2.5 1 2.5 2.5S59.5 53 58 53H38z"'),
         ("#d22f27", 'path d="M27 28h15c3 0 5 2 5 5v4H26c-1-4-1-7 1-9z"'),
         ("#3f3f3f", 'path d="M47 31h12c2 0 3 1 3 3v2H47z"'),
         ("#fcea2b", 'circle cx="20" cy="29" r="3.5"')],
        'path d="M24 24L15 49M24 24l-2-5M20 19h6"|path d="M47 37L57 49M59 36l5 6"'),
    "stop sign": (  # an octagonal stop sign on its post
        '<rect x="34" y="40.6" width="4" height="25" fill="#9b9b9a"/>'
        '<path fill="#d22f27" d="M29.1 7.4h13.8l9.7 9.7v13.8l-9.7 9.7H29.1l-9.7-9.7V17.1z"/>',
        f'<path {_LINE} d="M34 40.6v25h4v-25"/>'
        f'<path {_LINE} d="M29.1 7.4h13.8l9.7 9.7v13.8l-9.7 9.7H29.1l-9.7-9.7V17.1z"/>'
        f'<path {_LINE} d="M30.3 10.3h11.4l8 8v11.4l-8 8H30.3l-8-8V18.3z"/>'
        '<path fill="none" stroke="#000" stroke-linecap="round" stroke-linejoin="round" stroke-width="1.5" '
        'd="M27 21.5c-.5-.7-1.3-1-2.2-1-1.3 0-2.3.8-2.3 1.8 0 2.4 4.8 1.4 4.8 3.6 0 1.1-1 1.9-2.4 1.9-1 '
        '0-1.9-.4-2.4-1.1'
        'M29 20.5h5M31.5 20.5v7M43 27.5v-7h2.2c1.3 0 2.3.9 2.3 2s-1 2-2.3 2H43"/>'
        '<ellipse fill="none" stroke="#000" stroke-width="1.5" cx="38.5" cy="24" rx="2.3" ry="3.5"/>',
    ),
    "slanted stop sign": (  # a stop sign seen from the roadside at a slant: the octagon narrowed
        '<rect x="35" y="40.6" width="3.5" height="25" fill="#9b9b9a"/>'
        '<path fill="#d22f27" d="M31.4 7.4H40.6L47 17.1V30.9L40.6 40.6H31.4L25 30.9V17.1z"/>',
        f'<path {_LINE} d="M35 40.6v25h3.5v-25"/>'
        f'<path {_LINE} d="M31.4 7.4H40.6L47 17.1V30.9L40.6 40.6H31.4L25 30.9V17.1z"/>'
        f'<path {_LINE} d="M32.4 10.6H39.6L43.8 18.4V29.6L39.6 37.4H32.4L28.2 29.6V18.4z"/>'
        '<g transform="translate(36 24) scale(0.5 0.8) translate(-36 -24)">'
        '<path fill="none" stroke="#000" stroke-linecap="round" stroke-linejoin="round" stroke-width="1.5" '
        'd="M27 21.5c-.5-.7-1.3-1-2.2-1-1.3 0-2.3.8-2.3 1.8 0 2.4 4.8 1.4 4.8 3.6 0 1.1-1 1.9-2.4 1.9-1 '
        '0-1.9-.4-2.4-1.1'
        'M29 20.5h5M31.5 20.5v7M43 27.5v-7h2.2c1.3 0 2.3.9 2.3 2s-1 2-2.3 2H43"/>'
        '<ellipse fill="none" stroke="#000" stroke-width="1.5" cx="38.5" cy="24" rx="2.3" ry="3.5"/></g>',
    ),
    "garden bench": _art(  # a bench with armrests and a slatted back, seen from the front
        [("#a57939", 'path d="M10 14h52v18H10z"'), ("#6a462f", 'path d="M10 40h4v18h-4zM58 40h4v18h-4z"'),
         ("#a57939", 'path d="M6 34h60v6H6z"'),
         ("#6a462f", 'path d="M4 27h10v4H4zM58 27h10v4H58z"')],
        'path d="M18 14v18M26 14v18M34 14v18M42 14v18M50 14v18"|path d="M7 31v3M65 31v3"'),
    "backpack": _art(  # a school backpack from the front: top loop, a front pocket, straps at the sides
        [("#61b2e4", 'path d="M18 22c0-8 8-14 18-14s18 6 18 14v36c0 3-2 5-5 5H23c-3 0-5-2-5-5z"'),
         ("#1e50a0", 'path d="M24 42h24v14c0 2-1 3-3 3H27c-2 0-3-1-3-3z"')],
        'path d="M31 9c0-4 10-4 10 0"|path d="M24 47h24"|path d="M22 27c6-4 22-4 28 0"|'
        'path d="M18 26c-4 10-4 22 0 32M54 26c4 10 4 22 0 32"'),
    "striped tie": _art(  # a striped necktie: the knot and the blade
        [("#1e50a0", 'path d="M31 10h10l-2 7h-6z"'), ("#1e50a0", 'path d="M33 17h6l6 36-9 9-9-9z"')],
        'path d="M33 24.5l6-3M31.5 32l9-4M30.5 40l11-5M29 48l14-7"'),
    "trolley suitcase": _art(  # an upright suitcase with its pull-out handle and wheels
        [("#ea5a47", 'rect x="18" y="22" width="36" height="38" rx="4"'),
         ("#3f3f3f", 'circle cx="23" cy="62.5" r="2.5"'), ("#3f3f3f", 'circle cx="49" cy="62.5" r="2.5"')],
        'path d="M26 24v34M36 24v34M46 24v34"|path d="M29 22V7h14v15"'),
    "skis": _art(  # a pair of skis standing up with two ski poles
        [("#d22f27", 'path d="M25 64V16c0-5 1-9 4-11 1.5 2 2 4 2 7v52z"'),
         ("#d22f27", 'path d="M41 64V16c0-5 1-9 4-11 1.5 2 2 4 2 7v52z"'),
         ("#3f3f3f", 'path d="M24 36h8v6h-8zM40 36h8v6h-8z"')],
        'path d="M15 6l4 58M57 6l-4 58"|path d="M14 6h3M55 6h3"|circle cx="18.6" cy="58" r="2"|'
        'circle cx="53.4" cy="58" r="2"'),
    "baseball bat": _art(  # a wooden baseball bat, seen lying at a slant
        [("#a57939", 'path d="M34.5 62l-.5-24c0-6-2-10-2-20 0-6 2-10 4-10s4 4 4 10c0 10-2 14-2 20l-.5 24z"'),
         ("#6a462f", 'path d="M32.5 62h7v3h-7z"')],
        'path d="M34 52h4"', transform="rotate(40 36 36)"),
    "tennis racket": _art(  # a tennis racket standing up: strung head, throat and grip
        [("#d22f27", 'ellipse cx="36" cy="24" rx="15" ry="19"'), ("#ffffff", 'ellipse cx="36" cy="24" rx="12" ry="16"'),
         ("#d22f27", 'path d="M32 42.5l2 7.5h4l2-7.5z"'),
         ("#3f3f3f", 'rect x="33.5" y="50" width="5" height="16" rx="1.5"')],
        'path d="M28 12.1v23.8M32 8.9v30.2M36 8v32M40 8.9v30.2M44 12.1v23.8"|'
        'path d="M27.3 13h17.4M24.7 18.5h22.6M24 24h24M24.7 29.5h22.6M27.3 35h17.4"'),
    "wine glass": _art(  # a wine glass with red wine
        [("#ffffff", 'path d="M24 8h24c0 14-4 24-12 24S24 22 24 8z"'),
         ("#d22f27", 'path d="M24.6 17h22.8c-1 9-5 15-11.4 15S25.6 26 24.6 17z"'),
         ("#d0cfce", 'path d="M26 60c0-3 4-4 10-4s10 1 10 4z"')],
        'path d="M36 32v24"'),
    "fork": _art(  # a table fork, four tines up
        [("#d0cfce", 'path d="M27 6h3v12h2V6h3v12h2V6h3v12h2V6h3v14c0 5-4 8-9 8s-9-3-9-8z"'),
         ("#d0cfce", 'path d="M34 28h4l1 34c0 2-1 3-3 3s-3-1-3-3z"')]),
    "table knife": _art(  # a table knife, blade up
        [("#d0cfce", 'path d="M34 38V10c0-2 1-4 3-4 2 2 3 8 3 16 0 6-1 12-2 16z"'),
         ("#6a462f", 'path d="M33 38h6v26c0 1.5-1 2.5-3 2.5s-3-1-3-2.5z"')],
        'path d="M36 45h0M36 52h0M36 59h0"'),
    "teaspoon": _art(  # a spoon, bowl up
        [("#d0cfce", 'path d="M34.5 25c0 4-.5 8-.5 14l-.5 22c0 2 1 3 2.5 3s2.5-1 2.5-3l-.5-22c0-6-.5-10-.5-14z"'),
         ("#d0cfce", 'ellipse cx="36" cy="16" rx="7" ry="10"')],
        'ellipse cx="36" cy="17" rx="4" ry="6.5"'),
    "bowl": _art(  # an empty bowl, seen from the side and a little above
        [("#1e50a0", 'path d="M27 54h18l-2 6H29z"'),
         ("#61b2e4", 'path d="M8 32c0 14 12 24 28 24s28-10 28-24z"'),
         ("#92d3f5", 'ellipse cx="36" cy="32" rx="28" ry="7"')]),
    "bananas": _art(  # a bunch of three bananas, stems together on the left
        [("#a57939", 'path d="M10 21l5 7 3-2-5-7z"'),
         ("#fcea2b", 'path d="M17 25c12 12 30 12 40 0 1-2-1-3-2-2-8 5-22 2-36-2z"'),
         ("#fcea2b", 'path d="M16 27c10 18 34 22 46 10 1-2 0-4-2-3-10 6-26 0-42-10z"'),
         ("#fcea2b", 'path d="M15 29c7 24 34 32 49 19 1-2 0-4-2-3-12 8-30 0-45-19z"')],
        'path d="M56 24l2-1M61 37l2-1M63 49l2-1"'),
    "club sandwich": _art(  # a sandwich of two square slices seen from above at a corner: bread, lettuce, ham
        [("#f4aa41", 'path d="M10 39v5l22 10 32-10v-5l-32 10z"'),
         ("#ea5a47", 'path d="M10 36v3l22 10 32-10v-3l-32 10z"'),
         ("#5c9e31", 'path d="M10 32v4l22 10 32-10v-4l-32 10z"'),
         ("#f4aa41", 'path d="M10 27v5l22 10 32-10v-5l-32 10z"'),
         ("#f4aa41", 'path d="M10 27L42 17L64 27L32 37z"'), ("#fcea2b", 'path d="M16 27L42 19.5L58 27L32 34.5z"')]),
    "broccoli": _art(  # a head of broccoli: a pale stalk under a bumpy green crown
        [("#b1cc33", 'path d="M26 36h20l-6 8-1 18h-6l-1-18z"'),
         ("#5c9e31", 'path d="M16 38c-5-2-7-8-4-13 2-4 7-5 10-4 1-6 7-10 13-9 5 1 8 5 9 9 4-1 9 1 10 5 2 5-1 10-5 '
                     '12z"')],
        'path d="M26 28c2-2 5-2 7 0M38 25c2-2 5-2 7 0M22 33c2-1 4-1 5 1M46 32c2-1 4-1 5 1"|'
        'path d="M36 38v10"'),
    "carrot": _art(  # a carrot with its leaves, tip down to the left
        [("#5c9e31", 'path d="M47 21c0-6 2-12 6-16 1 5 0 11-3 15z"'),
         ("#5c9e31", 'path d="M51 25c5-3 11-4 16-2-4 4-10 5-15 4z"'),
         ("#5c9e31", 'path d="M50 23c3-5 8-8 13-9-1 5-6 9-11 10z"'),
         ("#f4aa41", 'path d="M12 61L41 21c3-3 8-3 11 0s3 8 0 11z"')],
        'path d="M22 50l4 2M29 41l4 2M36 32l4 2"'),
    "iced donut": _art(  # a ring doughnut with pink icing and sprinkles, seen a little from above
        [("#f4aa41", 'ellipse cx="36" cy="38" rx="28" ry="18"'), ("#ffa7c0", 'ellipse cx="36" cy="35" rx="23" ry="13"'),
         ("#ffffff", 'ellipse cx="36" cy="35" rx="8" ry="4.5"')],
        'path d="M20 30l3-1M27 25l2 2M44 25l3 1M52 32l-2 2M48 41l3-1M24 40l2 2M36 45h3M36 25h3"'),
    "potted plant": _art(  # a plant with broad leaves in a flower pot
        [("#5c9e31", 'path d="M36 42c-2-10-10-16-22-16 2 9 10 15 22 16z"'),
         ("#5c9e31", 'path d="M36 42c2-10 10-16 22-16-2 9-10 15-22 16z"'),
         ("#b1cc33", 'path d="M36 42c-6-8-6-22 0-32 6 10 6 24 0 32z"'),
         ("#ea5a47", 'path d="M23 46h26l-3 18H26z"'), ("#d22f27", 'path d="M20 41h32v5H20z"')],
        'path d="M36 40V16M34 40c-5-6-10-9-16-10M38 40c5-6 10-9 16-10"'),
    "bed": _art(  # a bed from the side: headboard on the left, pillow, blanket, footboard
        [("#a57939", 'path d="M12 44h48v8H12z"'), ("#ffffff", 'path d="M12 37h48v7H12z"'),
         ("#ffffff", 'path d="M14 29c0-1.5 1-2.5 2.5-2.5h8c1.5 0 2.5 1 2.5 2.5v8H14z"'),
         ("#61b2e4", 'path d="M25 33h36v13H25z"'),
         ("#6a462f", 'path d="M6 14h6v48H6z"'), ("#6a462f", 'path d="M60 30h6v32h-6z"')],
        'path d="M25 40h36"'),
    "toilet": _art(  # a toilet from the side: bowl on the left, cistern on the right
        [("#ffffff", 'rect x="46" y="10" width="14" height="24" rx="2"'), ("#d0cfce", 'path d="M44 7h18v4H44z"'),
         ("#ffffff", 'path d="M12 37h48c0 10-8 16-18 16h-2l2 10H26l2-10c-10-2-16-8-16-16z"'),
         ("#d0cfce", 'path d="M10 33h40v4H10z"')],
        'path d="M50 16h5"|path d="M22 63h24"'),
    "old tv": _art(  # a television set with a curved screen, two knobs and an aerial
        [("#a57939", 'rect x="8" y="22" width="56" height="38" rx="4"'),
         ("#61b2e4", 'rect x="13" y="27" width="36" height="28" rx="5"'),
         ("#3f3f3f", 'circle cx="57" cy="33" r="3"'), ("#3f3f3f", 'circle cx="57" cy="43" r="3"')],
        'path d="M36 22L24 6M36 22L48 6"|path d="M16 60v4M56 60v4"|path d="M54 51h6"'),
    "laptop": _art(  # an open laptop seen from the front: screen, keyboard deck
        [("#3f3f3f", 'path d="M14 10h44c1 0 2 1 2 2v32H12V12c0-1 1-2 2-2z"'), ("#92d3f5", 'path d="M16 14h40v26H16z"'),
         ("#d0cfce", 'path d="M12 44h48l8 12H4z"')],
        'path d="M13 47.5h46M10.5 51h51"|path d="M30 53.5h12"'),
    "slim remote": _art(  # a light remote control lying at a slant: power button, round pad, keys
        [("#d0cfce", 'rect x="29" y="4" width="14" height="64" rx="5"'), ("#d22f27", 'circle cx="36" cy="10" r="2"'),
         ("#9b9b9a", 'circle cx="36" cy="22" r="5"')],
        'circle cx="36" cy="22" r="1.5"|path d="M32.5 33h0M36 33h0M39.5 33h0M32.5 38h0M36 38h0M39.5 38h0'
        'M32.5 43h0M36 43h0M39.5 43h0M32.5 48h0M36 48h0M39.5 48h0"|path d="M33 56h6M33 60h6"',
        transform="rotate(35 36 36)"),
    "flip phone": _art(  # an opened flip phone: screen above the hinge, keypad below
        [("#9b9b9a", 'rect x="24" y="4" width="24" height="30" rx="4"'),
         ("#92d3f5", 'rect x="28" y="9" width="16" height="20"'),
         ("#3f3f3f", 'rect x="26" y="34" width="20" height="4"'),
         ("#9b9b9a", 'rect x="24" y="38" width="24" height="30" rx="4"')],
        'path d="M30 44h3M35 44h2M39 44h3M30 49h3M35 49h2M39 49h3M30 54h3M35 54h2M39 54h3M30 59h3M35 59h2M39 59h3"|'
        'path d="M33 6.5h6"'),
    "white microwave": _art(  # a white microwave oven: glass door with a handle, two dials
        [("#ffffff", 'rect x="6" y="16" width="60" height="40" rx="3"'),
         ("#92d3f5", 'rect x="11" y="21" width="36" height="30" rx="2"'),
         ("#d0cfce", 'circle cx="59" cy="27" r="3.5"'), ("#d0cfce", 'circle cx="59" cy="39" r="3.5"'),
         ("#3f3f3f", 'path d="M10 56h6v3h-6zM56 56h6v3h-6z"')],
        'path d="M52 16v40"|path d="M49.5 24v24"|path d="M59 27l2-2M59 39l2-2"'),
    "gas stove": _art(  # a kitchen range: four burners on top, knobs, the oven door with its window
        [("#9b9b9a", 'path d="M10 20h52l4 8H6z"'), ("#ffffff", 'path d="M6 28h60v34H6z"'),
         ("#3f3f3f", 'rect x="12" y="39" width="48" height="20" rx="2"'),
         ("#f1b31c", 'rect x="18" y="43" width="36" height="11"')],
        'ellipse cx="20" cy="24" rx="5" ry="1.8"|ellipse cx="52" cy="24" rx="5" ry="1.8"|'
        'ellipse cx="31" cy="22" rx="4" ry="1.2"|'
        'ellipse cx="41" cy="22" rx="4" ry="1.2"|circle cx="12" cy="32" r="1.8"|circle cx="60" cy="32" r="1.8"|'
        'path d="M18 35h36"|path d="M8 62v2M64 62v2"'),
    "chrome toaster": _art(  # a toaster from the side with one slice of toast up, its lever and dial
        [("#f4aa41", 'path d="M26 28V14c0-3 2-5 5-5h10c3 0 5 2 5 5v14z"'),
         ("#d0cfce", 'rect x="8" y="26" width="56" height="32" rx="12"'),
         ("#3f3f3f", 'rect x="62" y="34" width="6" height="4"'),
         ("#9b9b9a", 'circle cx="20" cy="44" r="3"')],
        'path d="M14 58v4M58 58v4"|path d="M30 34h20"'),
    "kitchen sink": _art(  # a kitchen sink set in a counter: basin, gooseneck tap, cupboard doors below
        [("#a57939", 'path d="M8 44h56v20H8z"'), ("#d0cfce", 'path d="M10 32h52l4 8H6z"'),
         ("#9b9b9a", 'path d="M4 40h64v4H4z"'), ("#61b2e4", 'path d="M20 33.5h32l2 5H18z"'),
         ("#9b9b9a", 'path d="M36 33V20c0-5 8-5 8 0v4h-2.5v-3.5c0-2-3-2-3 0V33z"')],
        'path d="M36 44v20"|path d="M32 50v4M40 50v4"'),
    "side-by-side fridge": _art(  # a tall two-door refrigerator: ice dispenser in the left door
        [("#ffffff", 'rect x="14" y="4" width="44" height="60" rx="3"'),
         ("#3f3f3f", 'rect x="18" y="14" width="10" height="12" rx="1"'),
         ("#9b9b9a", 'rect x="31" y="22" width="2.5" height="18"'),
         ("#9b9b9a", 'rect x="38.5" y="22" width="2.5" height="18"')],
        'path d="M36 4v60"|path d="M17 64v3M55 64v3"'),
    "vase of flowers": _art(  # a blue vase holding three flowers
        [("#ea5a47", 'circle cx="27" cy="13" r="5"'), ("#fcea2b", 'circle cx="36" cy="8" r="5"'),
         ("#ea5a47", 'circle cx="45" cy="13" r="5"'),
         ("#1e50a0", 'path d="M30 26h12l-1 4c5 5 9 12 9 20 0 6-3 11-6 14H28c-3-3-6-8-6-14 0-8 4-15 9-20z"')],
        'path d="M36 26V13M33 26l-5-8M39 26l5-8"|circle cx="27" cy="13" r="1.5"|circle cx="36" cy="8" r="1.5"|'
        'circle cx="45" cy="13" r="1.5"|path d="M24 44h24"'),
    "scissors": _art(  # a pair of scissors, open, blades up
        [("#d0cfce", 'path d="M38 36L49 5c-3 0-6 2-8 5L33 33z"'),
         ("#d22f27", 'path d="M33 35l-7 11h5l5-9z"'), ("#d22f27", 'path d="M39 35l7 11h-5l-5-9z"'),
         ("#d22f27", 'ellipse cx="26" cy="54" rx="7" ry="9"'), ("#ffffff", 'ellipse cx="26" cy="54" rx="4" ry="6"'),
         ("#d22f27", 'ellipse cx="46" cy="54" rx="7" ry="9"'), ("#ffffff", 'ellipse cx="46" cy="54" rx="4" ry="6"'),
         ("#d0cfce", 'path d="M34 36L23 5c3 0 6 2 8 5L39 33z"'), ("#3f3f3f", 'circle cx="36" cy="33" r="2"')]),
    "sitting teddy bear": _art(  # a teddy bear sitting, with a bow tie
        [("#a57939", 'circle cx="25" cy="10" r="5"'), ("#a57939", 'circle cx="47" cy="10" r="5"'),
         ("#a57939", 'ellipse cx="36" cy="46" rx="14" ry="15"'), ("#a57939", 'ellipse cx="20" cy="42" rx="5" ry="8"'),
         ("#a57939", 'ellipse cx="52" cy="42" rx="5" ry="8"'), ("#a57939", 'ellipse cx="25" cy="60" rx="8" ry="6"'),
         ("#a57939", 'ellipse cx="47" cy="60" rx="8" ry="6"'), ("#f4aa41", 'ellipse cx="36" cy="49" rx="8" ry="9"'),
         ("#a57939", 'circle cx="36" cy="20" r="12"'), ("#f4aa41", 'ellipse cx="36" cy="25" rx="5.5" ry="4"'),
         ("#d22f27", 'path d="M30 31l6 3 6-3v6l-6-3-6 3z"')],
        'path d="M31 17h0M41 17h0"|path d="M35 23h2"|ellipse cx="25" cy="61" rx="4" ry="3"|'
        'ellipse cx="47" cy="61" rx="4" ry="3"'),
    "blue hair drier": _art(  # a hair drier from the side, nozzle to the left, handle below
        [("#3f3f3f", 'path d="M6 17h14v12H6z"'), ("#61b2e4", 'rect x="18" y="13" width="42" height="20" rx="10"'),
         ("#d0cfce", 'circle cx="56" cy="23" r="7"'),
         ("#61b2e4", 'path d="M32 31h10l-1 27c0 2-2 3-4 3h-2c-2 0-3-1-3-3z"')],
        'path d="M52 19l8 8M52 27l8-8"|path d="M34 39h5"|path d="M37 61c0 4 4 6 8 6s9-2 12 0"'),
    "toothbrush": _art(  # a toothbrush at a slant, white bristles on its head
        [("#61b2e4", 'path d="M33 66c-1 0-2-1-2-2l1-40h8l1 40c0 1-1 2-2 2z"'),
         ("#61b2e4", 'path d="M33 24l1-8h4l1 8z"'),
         ("#61b2e4", 'rect x="32" y="3" width="7" height="14" rx="2"'),
         ("#ffffff", 'rect x="25" y="4" width="7" height="12"')],
        'path d="M25 7h7M25 10h7M25 13h7"', transform="rotate(30 36 36)"),
    "yellow hydrant": _art(  # a squat yellow fire hydrant: domed cap, side outlets, a big front outlet
        [("#f1b31c", 'rect x="33" y="6" width="6" height="5"'),
         ("#fcea2b", 'path d="M24 21c0-6 5-10 12-10s12 4 12 10z"'),
         ("#f1b31c", 'rect x="16" y="30" width="8" height="9"'), ("#f1b31c", 'rect x="48" y="30" width="8" height="9"'),
         ("#fcea2b", 'rect x="24" y="21" width="24" height="36"'),
         ("#f1b31c", 'rect x="20" y="21" width="32" height="4"'),
         ("#f1b31c", 'circle cx="36" cy="38" r="6"'), ("#f1b31c", 'rect x="20" y="57" width="32" height="6"')],
        'circle cx="36" cy="38" r="2"'),
    "double parking meter": _art(  # two parking meter heads on one post
        [("#3f3f3f", 'rect x="33" y="34" width="6" height="28"'),
         ("#3f3f3f", 'rect x="28" y="62" width="16" height="4"'),
         ("#3f3f3f", 'rect x="14" y="30" width="44" height="5"'),
         ("#9b9b9a", 'path d="M14 30V16c0-5 3-8 8-8s8 3 8 8v14z"'),
         ("#9b9b9a", 'path d="M42 30V16c0-5 3-8 8-8s8 3 8 8v14z"'),
         ("#ffffff", 'rect x="17" y="14" width="10" height="7" rx="2"'),
         ("#ffffff", 'rect x="45" y="14" width="10" height="7" rx="2"')],
        'path d="M20 25h4M48 25h4"'),
    "upright snowboard": _art(  # a red snowboard standing up, two bindings
        [("#d22f27", 'path d="M26 10c0-4 4-6 10-6s10 2 10 6v52c0 4-4 6-10 6s-10-2-10-6z"'),
         ("#3f3f3f", 'rect x="29" y="17" width="14" height="9" rx="2"'),
         ("#3f3f3f", 'rect x="29" y="46" width="14" height="9" rx="2"')],
        'path d="M26 36h20"'),
    "longboard": _art(  # a long surfboard lying flat, seen from the side, its fin under the tail
        [("#1e50a0", 'path d="M52 41l7 9 2-10z"'),
         ("#61b2e4", 'path d="M4 36c10-8 40-10 56-6 6 1 8 4 8 6s-2 5-8 6c-16 4-46 2-56-6z"')],
        'path d="M10 36h56"'),
    "red skateboard": _art(  # a skateboard from the side, tilted: kicked-up ends, trucks, yellow wheels
        [("#3f3f3f", 'path d="M14 40h10l-2 3h-6zM48 40h10l-2 3h-6z"'),
         ("#fcea2b", 'circle cx="19" cy="46" r="4"'), ("#fcea2b", 'circle cx="53" cy="46" r="4"'),
         ("#ea5a47", 'path d="M4 33c2 4 5 7 10 7h44c5 0 8-3 10-7l-2-1c-2 3-4 4-8 4H14c-4 0-6-1-8-4z"')],
        transform="rotate(-12 36 36)"),
    "baseball mitt": _art(  # a baseball glove: four fingers up, the thumb and its web on the left
        [("#a57939", 'path d="M22 62c-8-6-12-16-12-26 0-6 2-9 5-9s4 3 4 6V15c0-4 2-6 5-6s5 2 5 6v-2c0-4 2-6 5-6s5 '
                     '2 5 6v2'
                     'c0-4 2-6 5-6s5 2 5 6v4c0-3 2-5 4-5s4 2 4 5v18c0 12-6 22-12 28z"'),
         ("#6a462f", 'path d="M19 33c2 6 6 10 10 12V30c-4 0-8 1-10 3z"'), ("#6a462f", 'path d="M20 58h26v6H20z"')],
        'path d="M29 15v20M39 13v22M49 19v18"|path d="M21 38l6 2M21 43l6 1"'),
    # animals drawn whole, in profile with the head on the left (facing "left", as OpenMoji's animals)
    "horse": _art(  # a horse standing, head up on the left, mane and tail dark
        [("#6a462f", 'path d="M61 30c5 2 7 10 5 20-3-4-5-10-6-15z"'),
         ("#a57939", 'path d="M25 43h4l-1 17h-3zM31 43h4v17h-3zM46 43h4v17h-3zM52 43h4l-1 17h-3z"'),
         ("#a57939", 'path d="M7 24c-2 0-2-2-1-4 3-5 7-9 11-11l1-5 3 5c3 0 5 2 6 4l10 14c4-2 10-3 16-3 6 0 9 4 9 10 '
                     '0 6-4 10-10 10H30c-5 0-8-4-8-9l-4-8-5-2z"'),
         ("#6a462f", 'path d="M21 9c3 0 5 2 6 4l10 14-4 2-10-13z"'),
         ("#3f3f3f", 'path d="M25 60h4v3h-4zM31 60h4v3h-4zM46 60h4v3h-4zM52 60h4v3h-4z"')],
        'path d="M13 14h0"|path d="M7 21h2"'),
    "zebra": _art(  # a zebra standing, head on the left: white with black stripes, a short upright mane
        [("#3f3f3f", 'path d="M61 30c4 2 5 8 4 16l-3-1c0-5-1-10-2-13z"'),
         ("#ffffff", 'path d="M25 43h4l-1 17h-3zM31 43h4v17h-3zM46 43h4v17h-3zM52 43h4l-1 17h-3z"'),
         ("#ffffff", 'path d="M7 24c-2 0-2-2-1-4 3-5 7-9 11-11l1-5 3 5c3 0 5 2 6 4l10 14c4-2 10-3 16-3 6 0 9 4 9 10 '
                     '0 6-4 10-10 10H30c-5 0-8-4-8-9l-4-8-5-2z"'),
         ("#3f3f3f", 'path d="M21 9l3-1c2 1 3 3 4 5l10 14-3 2-11-15z"'),
         ("#3f3f3f", 'path d="M25 60h4v3h-4zM31 60h4v3h-4zM46 60h4v3h-4zM52 60h4v3h-4z"')],
        'path d="M13 14h0"|path d="M7 21h2"|path d="M15 12l4 3M14 17l7 2M17 22l7 3M21 28l6 2"|'
        'path d="M38 27c-1 6-1 11 1 17M44 25c-1 7-1 13 1 19M50 24c-1 7-1 13 1 20M56 26c-1 5-1 10 0 15"|'
        'path d="M25 48h4M25 54h4M31 48h4M31 54h4M46 48h4M46 54h4M52 48h4M52 54h4"'),
    "giraffe": _art(  # a giraffe standing, long neck up on the left, patches on a yellow coat
        [("#f1b31c", 'path d="M28 40h3l-1 24h-3zM34 41h3v23h-3zM48 41h3v23h-3zM53 40h3l-1 24h-3z"'),
         ("#f1b31c", 'path d="M16 12L22 8L36 30L28 38z"'), ("#f1b31c", 'ellipse cx="42" cy="34" rx="15" ry="9"'),
         ("#f1b31c", 'path d="M21 7l-1-4h-2l1 4c-4 1-9 3-13 7-1 2 0 3 2 3h5c3-1 6-3 10-4z"'),
         ("#a57939", 'circle cx="38" cy="31" r="3"'), ("#a57939", 'circle cx="46" cy="30" r="2.5"'),
         ("#a57939", 'circle cx="44" cy="37" r="2.5"'), ("#a57939", 'circle cx="51" cy="35" r="2.5"'),
         ("#a57939", 'circle cx="24" cy="20" r="2"'), ("#a57939", 'circle cx="29" cy="27" r="2"'),
         ("#3f3f3f", 'path d="M27 64h3v2h-3zM34 64h3v2h-3zM48 64h3v2h-3zM52 64h3v2h-3z"')],
        'path d="M14 10h0"|path d="M56 32c3 2 4 6 4 12"|path d="M23 6l2-4"'),
    "elephant": _art(  # an elephant standing, trunk down on the left, a big ear, a tusk
        [("#d0cfce", 'path d="M24 17c8-3 15 3 13 14-2 7-8 9-13 7z"'), ("#ffffff", 'path d="M16 36c-2 2-5 3-8 2l1 2c3 1 '
                                                                               '6 0 8-2z"')],
        'path d="M32 19.47A20 15 0 1 1 25 38.5"|path d="M24 16.4A11 11 0 1 0 24 37.6"|'
        'path d="M12 30c-4 6-6 14-4 22 1 3 5 3 5 0-1-6 0-11 4-16"|'
        'path d="M24 38.5V62h8V44.5M34 45.4V62h8V47M46 46.8V62h8V44.5M55 44V62h7V36.7"|path d="M17 23h0"|'
        'path d="M63 30c3 2 4 6 3 10"',
        fills=(("#9b9b9a", 'path d="M24 36h8v26h-8zM34 36h8v26h-8zM46 36h8v26h-8zM55 36h7v26h-7z"'),
               ("#9b9b9a", 'ellipse cx="43" cy="32" rx="20" ry="15"'),
               ("#9b9b9a", 'path d="M12 30c-4 6-6 14-4 22 1 3 5 3 5 0-1-6 0-11 4-16z"'),
               ("#9b9b9a", 'circle cx="21" cy="27" r="11"'))),
    "mouse": _art(  # a mouse in profile, nose on the left: round ear, long tail
        [("#9b9b9a", 'path d="M8 48c2-9 10-17 22-17 12 0 22 7 24 17z"'),
         ("#d0cfce", 'circle cx="27" cy="30" r="7"'), ("#ffa7c0", 'circle cx="27" cy="30" r="4"'),
         ("#ffa7c0", 'ellipse cx="22" cy="49" rx="3" ry="1.5"'),
         ("#ffa7c0", 'ellipse cx="44" cy="49" rx="3" ry="1.5"')],
        'path d="M17 40h0"|path d="M8 48h0"|path d="M54 47c8 1 13-3 12-10"|path d="M11 44l-6-2M11 46l-6 1"'),
    "lion": _art(  # a lion standing, head on the left in its mane, tufted tail
        [("#a57939", 'path d="M19 11l4 3 4-2 1 4 5 1-2 4 3 3-4 2 1 5-5 0-1 5-4-2-3 4-3-3-4 2-1-4-5-1 2-4-3-3 3-3-2-4 '
                     '4-1 1-4 4 1z"'),
         ("#f1b31c", 'circle cx="20" cy="25" r="8"'), ("#f4aa41", 'ellipse cx="15" cy="28" rx="4" ry="3"'),
         ("#a57939", 'circle cx="64" cy="23" r="3"')],
        'path d="M31 27.55A18 10 0 1 1 25.2 36.5"|path d="M27 41.5V60h4V41.5M33 44v16h4V44M49 44v16h4V44M55 41.5V60h4'
        'V41.5"|path d="M17 22h0M23 22h0"|path d="M14 27h2"|path d="M61 33c4-1 4-5 3-8"',
        fills=(("#f1b31c", 'path d="M27 38h4v22h-4zM33 38h4v22h-4zM49 38h4v22h-4zM55 38h4v22h-4z"'),
               ("#f1b31c", 'ellipse cx="43" cy="35" rx="18" ry="10"'))),
    "fox": _art(  # a fox standing, pointed snout on the left, white chin, bushy white-tipped tail
        [("#f4aa41", 'path d="M4 33l13-6 3-11 6 8c6 2 14 2 22 2 6 0 11 4 11 9s-5 9-11 9H28c-4 0-6-3-6-6l-4-2z"'),
         ("#ffffff", 'path d="M4 33l14 3-3-4z"'), ("#ffffff", 'path d="M66 46c2-1 4-3 4-5-2 2-4 3-6 3z"')],
        'path d="M58 32c6-4 12-2 12 6 0 6-8 8-16 5"|path d="M26 43v17h3V43M31 44v16h3V44M45 44v16h3V44M50 43.5V60h3'
        'V43"|path d="M18 30h0"',
        fills=(("#3f3f3f", 'path d="M26 40h3v20h-3zM31 40h3v20h-3zM45 40h3v20h-3zM50 40h3v20h-3z"'),
               ("#f4aa41", 'path d="M58 32c6-4 12-2 12 6 0 6-8 8-16 5L50 38z"'))),
    "wolf": _art(  # a grey wolf standing, long snout on the left, ears up, tail hanging
        [("#9b9b9a", 'path d="M3 30l15-5 4-11 5 9c6 2 14 2 20 2 7 0 11 4 11 9s-4 9-11 9H28c-4 0-6-3-6-6l-6-2z"'),
         ("#d0cfce", 'path d="M3 30l12 2 5 3-6 1z"')],
        'path d="M57 31c5 3 8 9 7 17-1 3-4 3-5 0-1-5-2-9-4-12"|path d="M24 42v20h4V42.5M30 43v19h4V43M45 43v19h4V43M51 '
        '42.5V62h4V42"|path d="M17 26h0"',
        fills=(("#9b9b9a", 'path d="M24 39h4v23h-4zM30 39h4v23h-4zM45 39h4v23h-4zM51 39h4v23h-4z"'),
               ("#9b9b9a", 'path d="M57 31c5 3 8 9 7 17-1 3-4 3-5 0-1-5-2-9-4-12L52 33z"'))),
    "frog": _art(  # a frog seen from above: bulging eyes, folded hind legs, splayed front feet
        [("#5c9e31", 'path d="M24 42c-10 0-16 8-14 16 2 3 6 3 8 1l6-8z"'),
         ("#5c9e31", 'path d="M48 42c10 0 16 8 14 16-2 3-6 3-8 1l-6-8z"'),
         ("#5c9e31", 'path d="M26 32l-10 6 2 3 10-4zM46 32l10 6-2 3-10-4z"'),
         ("#5c9e31", 'ellipse cx="36" cy="40" rx="13" ry="16"'), ("#5c9e31", 'ellipse cx="36" cy="24" rx="13" ry="9"'),
         ("#ffffff", 'circle cx="28" cy="17" r="5"'), ("#ffffff", 'circle cx="44" cy="17" r="5"'),
         ("#b1cc33", 'ellipse cx="36" cy="42" rx="7" ry="9"')],
        'circle cx="28" cy="17" r="1.5"|circle cx="44" cy="17" r="1.5"|path d="M30 28c4 2 8 2 12 0"|'
        'path d="M12 58l-4 3M16 59l-2 4M60 58l4 3M56 59l2 4M16 40l-4 1M56 40l4 1"'),
    # --- second pictures for frequent labels of COCO captions that had one picture ---
    "desktop pc": _art(  # a desktop computer: monitor on its foot, keyboard, the tower beside it
        [("#d0cfce", 'rect x="6" y="8" width="40" height="30" rx="2"'),
         ("#61b2e4", 'rect x="10" y="12" width="32" height="22"'),
         ("#9b9b9a", 'path d="M22 38h8v6h-8z"'), ("#9b9b9a", 'path d="M16 44h20v3H16z"'),
         ("#d0cfce", 'rect x="50" y="10" width="16" height="42" rx="2"'), ("#9b9b9a", 'path d="M6 52h40l4 10H2z"')],
        'path d="M54 16h8M54 20h8"|circle cx="58" cy="44" r="2"|path d="M8 55.5h36M6 59h40"'),
    "wooden pole": _art(  # a wooden utility pole with a crossarm and insulators
        [("#a57939", 'rect x="33" y="6" width="6" height="58"'),
         ("#6a462f", 'rect x="16" y="13" width="40" height="4"'),
         ("#d0cfce", 'path d="M19 9h4v4h-4zM28 9h4v4h-4zM40 9h4v4h-4zM49 9h4v4h-4z"')],
        'path d="M26 64h20"|path d="M36 17l-6 6M36 17l6 6"'),
    "panelled door": _art(  # a wooden door in its frame: four panels and a knob
        [("#6a462f", 'rect x="16" y="4" width="40" height="62"'),
         ("#a57939", 'rect x="20" y="8" width="32" height="58"'),
         ("#f4aa41", 'rect x="24" y="12" width="11" height="20"'),
         ("#f4aa41", 'rect x="37" y="12" width="11" height="20"'),
         ("#f4aa41", 'rect x="24" y="36" width="11" height="25"'),
         ("#f4aa41", 'rect x="37" y="36" width="11" height="25"'),
         ("#fcea2b", 'circle cx="49.5" cy="34" r="1.8"')]),
    "shower cubicle": _art(  # a shower cubicle: glass walls on a tray, the shower head spraying inside
        [("#92d3f5", 'rect x="12" y="8" width="48" height="50"'), ("#d0cfce", 'path d="M8 58h56v6H8z"'),
         ("#9b9b9a", 'path d="M30 16h10l2 4H28z"')],
        'path d="M36 8v50"|path d="M52 48V12H35v4"|path d="M31 24l-2 8M35 24v10M39 24l2 8"|circle cx="52" cy="40" '
        'r="2"'),
    "sash window": _art(  # a window of four panes over a sill, curtains drawn to the sides
        [("#ffffff", 'rect x="14" y="8" width="44" height="50"'),
         ("#92d3f5", 'rect x="18" y="12" width="36" height="42"'),
         ("#ea5a47", 'path d="M10 6h10c-2 14-2 34 2 52H10z"'), ("#ea5a47", 'path d="M62 6H52c2 14 2 34-2 52h12z"'),
         ("#d0cfce", 'path d="M8 58h56v5H8z"')],
        'path d="M36 12v42M18 33h36"|path d="M8 6h56"'),
    "clawfoot bathtub": _art(  # a free-standing bathtub on four feet, a tap on its end
        [("#f1b31c", 'path d="M16 48l-3 10h4l3-8zM56 48l3 10h-4l-3-8z"'),
         ("#ffffff", 'path d="M8 30h56c0 12-6 20-16 20H24c-10 0-16-8-16-20z"'), ("#d0cfce", 'path d="M6 26h60v4H6z"'),
         ("#9b9b9a", 'path d="M54 26v-9h8v3h-4v6z"')]),
    "boulders": _art(  # a big rock and a small one beside it
        [("#9b9b9a", 'path d="M8 60c-2-10 4-20 12-24 6-10 18-12 26-6 10 0 18 8 18 18 0 4-1 8-2 12z"'),
         ("#d0cfce", 'path d="M50 60c0-6 4-9 8-9s8 3 8 9z"')],
        'path d="M24 40l6 6-2 6M40 34l-4 8"|path d="M4 60h64"'),
    "swing set": _art(  # a playground swing: an A-frame at each end, a top bar, one seat on two ropes
        [("#d22f27", 'path d="M10 64l7-52h3l-7 52zM26 64l-7-52h3l7 52z"'),
         ("#d22f27", 'path d="M46 64l7-52h3l-7 52zM62 64'
                     'l-7-52h3l7 52z"'),
         ("#d22f27", 'rect x="14" y="8" width="44" height="4"'),
         ("#a57939", 'rect x="27" y="46" width="18" height="4"')],
        'path d="M30 12v34M42 12v34"'),
    "cheval mirror": _art(  # an oval standing mirror in a wooden frame on a stand
        [("#a57939", 'ellipse cx="36" cy="28" rx="16" ry="22"'),
         ("#92d3f5", 'ellipse cx="36" cy="28" rx="12" ry="18"')],
        'path d="M28 20l7-7M29 28l12-12"|path d="M36 50v8M30 58h12M36 58l-8 6M36 58l8 6"'),
    "candlestick": _art(  # a lit candle in a brass candlestick
        [("#fcea2b", 'path d="M36 5c4 5 5 9 3 12-1 2-5 2-6 0-2-3-1-7 3-12z"'),
         ("#ffffff", 'rect x="31" y="21" width="10" height="29"'),
         ("#f1b31c", 'path d="M22 50h28c0 4-4 6-8 6H30c-4 0-8-2-8-6z"'),
         ("#f1b31c", 'rect x="33" y="56" width="6" height="4"'),
         ("#f1b31c", 'ellipse cx="36" cy="62" rx="15" ry="3.5"')],
        'path d="M36 17v4"|path d="M33 21v6"'),
    "cardboard box": _art(  # a closed cardboard box seen at a corner, taped across the top
        [("#a57939", 'path d="M10 28h36v32H10z"'), ("#6a462f", 'path d="M46 28l14-10v32L46 60z"'),
         ("#f4aa41", 'path d="M10 28l14-10h36L46 28z"')],
        'path d="M28 28l14-10M28 28v8"'),
    "water jug": _art(  # a glass jug of water with a spout and a handle
        [("#92d3f5", 'path d="M50 24c9 0 12 6 12 12s-3 12-12 12v-4c6 0 8-4 8-8s-2-8-8-8z"'),
         ("#92d3f5", 'path d="M22 14l-7-4 3 9z"'),
         ("#92d3f5", 'path d="M22 14h24l-2 6c4 4 6 10 6 18v18c0 4-3 6-6 6H24c-3 0-6-2-6-6V38c0-8 2-14 6-18z"')],
        'path d="M19 32h30"'),
    "lantern street light": _art(  # an old street lamp: a lantern on a cast post
        [("#3f3f3f", 'rect x="34" y="20" width="4" height="42"'), ("#3f3f3f", 'path d="M28 62h16v4H28z"'),
         ("#fcea2b", 'path d="M28 8h16l-2 12H30z"'), ("#3f3f3f", 'path d="M26 8l10-5 10 5z"')],
        'path d="M28 26h16"|path d="M36 8v12"'),
    "picnic basket": _art(  # a wicker picnic basket with its lid and a handle
        [("#f1b31c", 'path d="M10 34h52l-5 26H15z"'), ("#a57939", 'path d="M8 29h56v5H8z"')],
        'path d="M20 29c0-22 32-22 32 0"|path d="M12 41h48M13.5 48h45M15 55h42M22 34l2 26M36 34v26M50 34l-2 26"'),
    "berry bush": _art(  # a round bush with red berries
        [("#5c9e31", 'path d="M10 60c-6-4-6-14 0-18-2-8 6-14 12-12 2-8 12-10 18-6 6-4 16 0 16 8 8 0 12 10 6 16 4 6 0 '
                     '12-4 '
                     '12z"'),
         ("#d22f27", 'circle cx="24" cy="40" r="2.5"'), ("#d22f27", 'circle cx="40" cy="32" r="2.5"'),
         ("#d22f27", 'circle cx="50" cy="46" r="2.5"'), ("#d22f27", 'circle cx="32" cy="50" r="2.5"')],
        'path d="M6 60h60"|path d="M36 60v-6"'),
    "arch bridge": _art(  # a stone bridge on one arch, a railing on top
        [("#d0cfce", 'path d="M4 36h64v28H58c0-10-10-18-22-18s-22 8-22 18H4z"'), ("#9b9b9a", 'path d="M2 32h68v4H2z"')],
        'path d="M6 32V22h60v10M16 22v10M26 22v10M36 22v10M46 22v10M56 22v10"|path d="M14 42l4 4M54 42l-4 4"'),
    "hen": _art(  # a hen in profile, head on the left: red comb and wattle, a tail up behind
        [("#ffffff", 'path d="M17 22c1-5 5-8 10-7 5 1 7 6 6 11l-1 4c6 2 14 2 20-2l4-8c3-4 7-6 10-5-1 6-2 12-4 16-1 '
                     '10-10 18-22 18-12 0-20-8-21-18-1-3-2-6-2-9z"'),
         ("#d22f27", 'path d="M20 16c0-3 2-4 4-2 1-3 4-3 4 0 2-2 4 0 2 3z"'), ("#f4aa41", 'path d="M17 21l-6 2 6 3z"'),
         ("#d22f27", 'ellipse cx="17" cy="29" rx="2" ry="3"')],
        'path d="M22 20h0"|path d="M32 38c4 6 12 8 18 4"|path d="M36 51v9l-4 2M36 60l4 2M44 50v10l-4 2M44 60l4 2"'),
    "goat": _art(  # a white goat standing, head on the left: horns curving back, a beard, a short tail up
        [("#ffffff", 'path d="M58 28l5-5 2 2-5 5z"'),
         ("#ffffff", 'path d="M26 41h4v20h-4zM32 41h4v20h-4zM46 41h4v20h-4zM52 41h4v20h-4z"'),
         ("#ffffff", 'path d="M10 26c-2 0-3-2-2-4l8-8c2-2 5-3 8-2l4 2 6 10c4-1 8-1 14-1 8 0 12 4 12 10 0 5-4 9-10 '
                     '9H30c-5 0-8-4-8-9l-2-6-5-1z"'),
         ("#9b9b9a", 'path d="M22 12c2-6 8-8 13-6-4 1-7 4-8 8z"'), ("#d0cfce", 'path d="M10 26l1 7 4-6z"'),
         ("#3f3f3f", 'path d="M26 61h4v3h-4zM32 61h4v3h-4zM46 61h4v3h-4zM52 61h4v3h-4z"')],
        'path d="M16 18h0"|path d="M25 16l6 3"'),
    "rabbit": _art(  # a grey rabbit sitting, head on the left, long ears up, a white tail
        [("#d0cfce", 'path d="M21 25c-2-10 0-18 4-20 3 4 2 12-1 20z"'),
         ("#d0cfce", 'path d="M25 26c1-10 5-16 9-17 2 5-1 '
                     '12-5 18z"'),
         ("#ffffff", 'circle cx="56" cy="46" r="4"'), ("#d0cfce", 'ellipse cx="40" cy="44" rx="16" ry="14"'),
         ("#d0cfce", 'circle cx="22" cy="32" r="9"'), ("#d0cfce", 'ellipse cx="46" cy="57" rx="10" ry="4"'),
         ("#d0cfce", 'ellipse cx="28" cy="57" rx="5" ry="3"')],
        'path d="M19 29h0"|path d="M13 33h1"|path d="M23 21c-1-5 0-10 2-13M27 22c1-5 3-9 5-10"'),
    "palm tree": _art(  # a palm tree: a leaning trunk, fronds and coconuts
        [("#a57939", 'path d="M30 64c2-12 4-24 6-38h4c-1 14-3 26-4 38z"'),
         ("#5c9e31", 'path d="M38 26c-8-6-18-6-26 2 8-2 16 0 26-2z"'),
         ("#5c9e31", 'path d="M38 26c8-6 18-6 26 2-8-2-16 0-26-2z"'),
         ("#5c9e31", 'path d="M38 26c-4-8-12-14-20-12 6 2 14 8 20 12z"'),
         ("#5c9e31", 'path d="M38 26c4-8 12-14 20-12-6 2-14 '
                     '8-20 12z"'),
         ("#6a462f", 'circle cx="35" cy="29" r="2.5"'), ("#6a462f", 'circle cx="41" cy="29" r="2.5"')],
        'path d="M33 40h5M32 48h5M31 56h5"|path d="M24 64h20"'),
    # --- more second pictures: less frequent nouns of COCO captions ---
    "tennis ball seam": _art(  # a tennis ball with its curved seam
        [("#b1cc33", 'circle cx="36" cy="36" r="22"')], 'path d="M19 22c8 6 8 22 0 28M53 22c-8 6-8 22 0 28"'),
    "egg in an egg cup": _art(  # a boiled egg standing in an egg cup
        [("#ffffff", 'path d="M25 36c0-10 5-22 11-22s11 12 11 22z"'),
         ("#ea5a47", 'path d="M23 36h26c0 8-6 13-13 13s-13-5-13-13z"'), ("#ea5a47", 'path d="M33 49h6v6h-6z"'),
         ("#ea5a47", 'ellipse cx="36" cy="58" rx="10" ry="3"')]),
    "brown onion": _art(  # a brown onion bulb with its sprout and roots
        [("#b1cc33", 'path d="M34 14c0-4 1-8 2-10 1 2 2 6 2 10z"'),
         ("#f4aa41", 'path d="M36 14c-2 6-16 12-16 26 0 10 7 18 16 18s16-8 16-18c0-14-14-20-16-26z"')],
        'path d="M32 58l-2 4M36 58v5M40 58l2 4"|path d="M31 24c-6 8-6 22 0 32M41 24c6 8 6 22 0 32"'),
    "chocolate bar": _art(  # a bar of chocolate half out of its red wrapper
        [("#6a462f", 'path d="M14 10h44v28H14z"'), ("#d22f27", 'path d="M14 36l4-2 4 2 4-2 4 2 4-2 4 2 4-2 4 2 4-2 4 2 '
                     '4-2 4 2v26H14z"')],
        'path d="M28.7 10v25M43.3 10v25M14 19h44M14 28h44"|path d="M22 48h28"', transform="rotate(-10 36 36)"),
    "cushion": _art(  # a square cushion, puffed up, a button in the middle
        [("#61b2e4", 'path d="M12 14c8 2 40 2 48 0-2 8-2 36 0 44-8-2-40-2-48 0 2-8 2-36 0-44z"')],
        'circle cx="36" cy="36" r="2"|path d="M16 18l16 14M56 18L40 32M16 54l16-14M56 54L40 40"'),
    "wooden tray": _art(  # a wooden serving tray seen from above at a slant, with its rim
        [("#6a462f", 'path d="M6 36v5h60v-5z"'), ("#a57939", 'path d="M6 36l9-14h42l9 14z"')],
        'path d="M12 34l6-9h36l6 9z"|path d="M20 23.5h6M46 23.5h6"'),
    "pet cage": _art(  # a small animal cage: barred box on a red base, a handle and a door
        [("#ffffff", 'rect x="12" y="16" width="48" height="40"'), ("#d22f27", 'path d="M10 56h52v8H10z"'),
         ("#d22f27", 'path d="M10 12h52v4H10z"')],
        'path d="M18 16v40M24 16v40M48 16v40M54 16v40"|path d="M30 12c0-5 12-5 12 0"|'
        'path d="M30 30h12v22H30zM36 30v22"'),
    "leafy branch": _art(  # a branch with green leaves
        [("#a57939", 'path d="M6 52c16-6 36-18 60-34l1 2c-22 16-42 28-60 34z"'),
         ("#5c9e31", 'path d="M24 44c-2-8 2-14 8-16 1 7-2 13-8 16z"'),
         ("#5c9e31", 'path d="M38 36c0-8 5-13 11-14 0 7-4 12-11 14z"'),
         ("#5c9e31", 'path d="M50 28c1-7 6-11 12-11-1 6-6 10-12 11z"'),
         ("#5c9e31", 'path d="M28 47c6 5 14 5 18 1-6-5-13-5-18-1z"'),
         ("#5c9e31", 'path d="M43 39c6 3 13 2 17-3-6-3-13-2-17 3z"')]),
    "tied curtains": _art(  # a pair of curtains on a rail, tied back
        [("#d22f27", 'path d="M8 9h20c-2 14-4 24-10 30 4 8 6 16 6 24H8z"'),
         ("#d22f27", 'path d="M64 9H44c2 14 4 24 10 30-4 8-6 16-6 '
                     '24h16z"'),
         ("#6a462f", 'rect x="4" y="6" width="64" height="3"')],
        'path d="M12 39h8M52 39h8"|path d="M14 9v28M20 9c0 8-1 14-3 20M58 9v28M52 9c0 8 1 14 3 20"'),
    "toothpaste tube": _art(  # a tube of toothpaste lying down, its cap on the right
        [("#d0cfce", 'path d="M8 28h4v16H8z"'), ("#ffffff", 'path d="M12 28l38 2v12l-38 2z"'),
         ("#61b2e4", 'path d="M22 28.5l16 .8v13.4l-16 .8z"'), ("#ffffff", 'path d="M50 31h6v10h-6z"'),
         ("#1e50a0", 'path d="M56 32h8v8h-8z"')]),
    "bookcase": _art(  # a bookcase of three shelves holding books
        [("#a57939", 'rect x="12" y="4" width="48" height="62"'),
         ("#6a462f", 'rect x="16" y="8" width="40" height="16"'),
         ("#6a462f", 'rect x="16" y="28" width="40" height="16"'),
         ("#6a462f", 'rect x="16" y="48" width="40" height="14"'),
         ("#d22f27", 'rect x="17" y="11" width="4" height="13"'),
         ("#1e50a0", 'rect x="21" y="10" width="5" height="14"'),
         ("#fcea2b", 'rect x="26" y="12" width="4" height="12"'),
         ("#5c9e31", 'rect x="30" y="11" width="5" height="13"'),
         ("#ea5a47", 'path d="M37 24l6-12 3 1.5-6 10.5z"'),
         ("#61b2e4", 'rect x="40" y="31" width="5" height="13"'),
         ("#d22f27", 'rect x="45" y="30" width="4" height="14"'),
         ("#f1b31c", 'rect x="49" y="32" width="6" height="12"'),
         ("#5c9e31", 'rect x="18" y="51" width="5" height="11"'),
         ("#1e50a0", 'rect x="23" y="50" width="4" height="12"'),
         ("#ea5a47", 'rect x="27" y="52" width="5" height="10"')]),
    "spire clock tower": _art(  # a slim clock tower under a pointed spire
        [("#d0cfce", 'rect x="26" y="24" width="20" height="40"'), ("#6a462f", 'path d="M24 24l12-18 12 18z"'),
         ("#ffffff", 'circle cx="36" cy="34" r="7"'), ("#3f3f3f", 'path d="M32 64v-6c0-2 2-3 4-3s4 1 4 3v6z"')],
        'path d="M36 34v-4M36 34l3 2"|path d="M31 44h10v6H31z"|path d="M20 64h32"'),
    "sitting baby": _art(  # a baby sitting up: a big head, a romper and a nappy
        [("#fadcbc", 'path d="M25 35c-6 2-9 6-9 11l4 1c0-4 2-7 6-8zM47 35c6 2 9 6 9 11l-4 1c0-4-2-7-6-8z"'),
         ("#92d3f5", 'path d="M24 44c0-7 5-11 12-11s12 4 12 11v4H24z"'),
         ("#ffffff", 'path d="M22 46h28c0 6-6 10-14 10s-14-4-14-10z"'),
         ("#fadcbc", 'ellipse cx="21" cy="57" rx="7" ry="4"'), ("#fadcbc", 'ellipse cx="51" cy="57" rx="7" ry="4"'),
         ("#fadcbc", 'circle cx="36" cy="20" r="12"')],
        'path d="M36 8c-2-3 1-5 3-3"|path d="M31 19h0M41 19h0"|path d="M33 25c2 1.5 4 1.5 6 0"'),
    "breaking wave": _art(  # a big wave curling over, foam on its crest
        [("#61b2e4", 'path d="M4 62c2-22 16-42 38-46 12-2 24 4 26 14 1 5-3 9-7 7-1-5-6-8-11-6-7 3-7 13 0 17 5 3 12 2 '
                     '16 0-1 '
                     '8-6 14-12 14z"')],
        'path d="M42 16c10 0 18 4 22 10M12 48c4-8 10-14 18-18"|path d="M2 62h68"'),
    # --- third pictures for COCO categories ---
    "paper coffee cup": _art(  # a takeaway coffee cup with its lid and a cardboard sleeve
        [("#ffffff", 'path d="M22 16h28l-4 46H26z"'), ("#9b9b9a", 'path d="M20 10h32l-1 6H21z"'),
         ("#9b9b9a", 'path d="M30 7h12v3H30z"'), ("#a57939", 'path d="M23.5 30h25l-1.4 16H24.9z"')]),
    "wooden spoon": _art(  # a wooden cooking spoon at a slant
        [("#f4aa41", 'path d="M34.5 24l-1 38c0 2 1 3 2.5 3s2.5-1 2.5-3l-1-38z"'),
         ("#f4aa41", 'ellipse cx="36" cy="14" rx="8" ry="11"')],
        'ellipse cx="36" cy="14" rx="5" ry="7"', transform="rotate(30 36 36)"),
    "kitchen knife": _art(  # a large kitchen knife at a slant: a broad blade, a dark handle
        [("#d0cfce", 'path d="M30 42V12c0-3 1-5 3-6 5 2 9 10 9 20v16z"'), ("#9b9b9a", 'path d="M29 42h14v3H29z"'),
         ("#3f3f3f", 'path d="M30 45h12v18c0 2-2 3-6 3s-6-1-6-3z"')], transform="rotate(-40 36 36)"),
    "kitchen chair": _art(  # a wooden chair from the side: the seat opens to the left, the back on the right
        [("#a57939", 'path d="M44 8h4v56h-4z"'), ("#a57939", 'path d="M16 36h32v5H16z"'),
         ("#a57939", 'path d="M18 41h4v23h-4z"'),
         ("#6a462f", 'path d="M43 10h6v10h-6z"')],
        'path d="M22 54h22"'),
    "round table": _art(  # a round dining table on a pedestal
        [("#6a462f", 'path d="M33 38h6v18h-6z"'), ("#6a462f", 'path d="M22 58c0-2 6-4 14-4s14 2 14 4v2H22z"'),
         ("#6a462f", 'path d="M8 28v4c0 4 12 8 28 8s28-4 28-8v-4z"'),
         ("#a57939", 'ellipse cx="36" cy="28" rx="28" ry="8"')]),
    "flat tv": _art(  # a flat-screen television on its stand
        [("#3f3f3f", 'rect x="6" y="12" width="60" height="36" rx="2"'),
         ("#61b2e4", 'rect x="9" y="15" width="54" height="30"'),
         ("#9b9b9a", 'path d="M32 48h8v6h-8z"'), ("#9b9b9a", 'path d="M20 54h32v4H20z"')],
        'path d="M14 38l14-18M20 40l10-13"'),
    "retro fridge": _art(  # a round-topped refrigerator of the fifties: freezer door above, chrome handles
        [("#61b2e4", 'path d="M20 14c0-6 4-10 16-10s16 4 16 10v48H20z"'),
         ("#d0cfce", 'rect x="45" y="14" width="3" height="7"'),
         ("#d0cfce", 'rect x="45" y="31" width="3" height="13"')],
        'path d="M20 25h32"|path d="M22 62v3M50 62v3"|path d="M30 56h12"'),
    "electric toothbrush": _art(  # an electric toothbrush standing on its charger
        [("#ffffff", 'path d="M30 30h12v28c0 3-3 5-6 5s-6-2-6-5z"'), ("#ffffff", 'path d="M33 14h6v16h-6z"'),
         ("#ffffff", 'rect x="32" y="5" width="8" height="10" rx="3"'),
         ("#61b2e4", 'rect x="33.5" y="6.5" width="5" height="6" rx="1"'),
         ("#61b2e4", 'circle cx="36" cy="40" r="3"'), ("#d0cfce", 'path d="M26 60h20v6H26z"')]),
    "diamond kite": _art(  # a diamond kite with crossed spars and a tail of bows
        [("#d22f27", 'path d="M36 4L56 24L36 52L16 24z"'), ("#fcea2b", 'path d="M36 4L56 24H36z"'),
         ("#fcea2b", 'path d="M36 24H16l20 28z"'), ("#1e50a0", 'path d="M31 58l5 2-5 2zM41 58l-5 2 5 2z"'),
         ("#1e50a0", 'path d="M31 66l5 2-5 2zM41 66l-5 2 5 2z"')],
        'path d="M36 4v48M16 24h40"|path d="M36 52c-3 3 3 5 0 8s3 5 0 8"'),
    "pizza slice": _art(  # a slice of pizza, crust up: cheese and pepperoni
        [("#fcea2b", 'path d="M36 64L10 14c16-6 36-6 52 0z"'),
         ("#f4aa41", 'path d="M10 14c16-6 36-6 52 0l-3 6c-14-5-32-5-46 0z"'),
         ("#d22f27", 'circle cx="29" cy="29" r="4"'), ("#d22f27", 'circle cx="43" cy="29" r="4"'),
         ("#d22f27", 'circle cx="36" cy="43" r="3.5"')]),
    "flower pot": _art(  # a flowering plant in a pot
        [("#5c9e31", 'path d="M36 34c-6-2-10 0-12 4 6 2 10 0 12-4z"'),
         ("#5c9e31", 'path d="M36 30c6-2 10 0 12 4-6 2-10 0-12-4z"'),
         ("#ffa7c0", 'circle cx="36" cy="8" r="4"'), ("#ffa7c0", 'circle cx="42" cy="14" r="4"'),
         ("#ffa7c0", 'circle cx="36" cy="20" r="4"'), ("#ffa7c0", 'circle cx="30" cy="14" r="4"'),
         ("#fcea2b", 'circle cx="36" cy="14" r="3"'),
         ("#ea5a47", 'path d="M24 46h24l-3 18H27z"'), ("#d22f27", 'path d="M22 42h28v5H22z"')],
        'path d="M36 42V24"'),
    "woolly sheep": _art(  # a sheep in profile, head on the left: a woolly body, dark face and legs
        [("#3f3f3f", 'path d="M22 44h3v16h-3zM28 44h3v16h-3zM44 44h3v16h-3zM50 44h3v16h-3z"'),
         ("#ffffff", 'path d="M18 40c-4-4-2-10 3-11 0-6 7-9 11-6 3-4 10-4 12 0 4-3 10-1 10 4 5 1 7 7 3 11 2 5-3 9-7 '
                     '7-2 '
                     '4-9 5-12 2-3 3-10 3-12-1-5 1-9-3-8-6z"'),
         ("#3f3f3f", 'path d="M11 25l-6-1 3 4z"'), ("#3f3f3f", 'ellipse cx="14" cy="31" rx="6" ry="8"')]),
    "holstein cow": _art(  # a black-and-white cow in profile, head on the left
        [("#ffffff", 'path d="M24 44h4v18h-4zM30 44h4v18h-4zM48 44h4v18h-4zM54 44h4v18h-4z"'),
         ("#ffffff", 'path d="M22 24h30c6 0 10 4 10 10v6c0 4-3 6-6 6H26c-4 0-6-3-6-6z"'),
         ("#ffa7c0", 'path d="M40 46c0 3 2 5 4 5s4-2 4-5z"'),
         ("#3f3f3f", 'path d="M30 26c4 0 6 3 5 6s-5 4-8 2-1-8 3-8z"'),
         ("#3f3f3f", 'path d="M45 30c3-1 7 1 7 4s-4 5-7 3-3-6 0-7z"'),
         ("#d0cfce", 'path d="M13 15l-2-5 3 1 1 4zM19 15l1-5 2 2-1 3z"'), ("#ffffff", 'path d="M23 19l6-3-1 5z"'),
         ("#ffffff", 'path d="M8 22c0-4 3-7 7-7h4c3 0 5 3 5 6v6c0 3-2 5-5 5h-8c-2 0-3-2-3-4z"'),
         ("#ffa7c0", 'ellipse cx="10" cy="29" rx="4" ry="3.5"'),
         ("#3f3f3f", 'path d="M24 62h4v2h-4zM30 62h4v2h-4zM48 62h4v2h-4zM54 62h4v2h-4z"')],
        'path d="M14 21h0"|path d="M62 30c3 2 3 10 2 14"'),
    # --- more third pictures for COCO categories (furniture, electronics, kitchen things and food) ---
    "chesterfield sofa": _art(  # a brown leather chesterfield from the front: buttoned back, rolled arms
        [("#a57939", 'path d="M16 20h40v20H16z"'),
         ("#a57939", 'path d="M16 40h40v8H16z"'), ("#6a462f", 'path d="M16 48h40v6H16z"'),
         ("#a57939", 'path d="M4 26a6 6 0 0 1 12 0v28H4z"'), ("#a57939", 'path d="M56 26a6 6 0 0 1 12 0v28H56z"'),
         ("#6a462f", 'path d="M6 54h5v4H6zM61 54h5v4h-5z"')],
        'path d="M22 26h0M30 26h0M38 26h0M46 26h0M26 31h0M34 31h0M42 31h0M50 31h0M22 36h0M30 36h0M38 36h0M46 36h0"|'
        'circle cx="10" cy="26" r="2.5"|circle cx="62" cy="26" r="2.5"|path d="M36 40v8"'),
    "bunk bed": _art(  # a wooden bunk bed from the side: two beds one above the other between tall posts
        [("#ea5a47", 'path d="M11 18h50v6H11z"'), ("#ffffff", 'path d="M13 14c0-1 1-2 2-2h8c1 0 2 1 2 2v4H13z"'),
         ("#a57939", 'path d="M11 24h50v5H11z"'),
         ("#61b2e4", 'path d="M11 45h50v7H11z"'), ("#ffffff", 'path d="M13 41c0-1 1-2 2-2h8c1 0 2 1 2 2v4H13z"'),
         ("#a57939", 'path d="M11 52h50v5H11z"'),
         ("#6a462f", 'path d="M5 6h6v60H5z"'), ("#6a462f", 'path d="M61 6h6v60h-6z"')]),
    "front toilet": _art(  # a toilet seen from the front: cistern with its button, the seat, the bowl on its foot
        [("#ffffff", 'rect x="20" y="8" width="32" height="18" rx="1"'), ("#d0cfce", 'path d="M18 4h36v4H18z"'),
         ("#ffffff", 'path d="M30 26h12v4H30z"'),
         ("#ffffff", 'path d="M14 34h44c0 9-6 15-13 17l2 13H27l2-13c-7-2-15-8-15-17z"'),
         ("#d0cfce", 'rect x="12" y="30" width="48" height="4" rx="2"'),
         ("#d0cfce", 'circle cx="36" cy="16" r="3"')],
        'path d="M24 64h24"'),
    "angled laptop": _art(  # an open laptop seen at an angle: silver deck with keys and a touchpad, the screen up
        [("#3f3f3f", 'path d="M30 8L63 16L66 50L32 42z"'), ("#61b2e4", 'path d="M33 12L60 18.5L62.5 46L35 39.5z"'),
         ("#d0cfce", 'path d="M32 42L66 50L40 62L6 52z"'),
         ("#9b9b9a", 'path d="M23.5 54.5L30.3 56.5L35.5 54.5L28.7 52.5z"')],
        'path d="M31.9 45.5L55.7 52.5M28 47L51.8 54M24.1 48.5L47.9 55.5"|path d="M38 16l10 24"'),
    "smartphone with apps": _art(  # a black smartphone at a slant, its screen on, rows of app icons
        [("#3f3f3f", 'rect x="22" y="4" width="28" height="64" rx="5"'),
         ("#92d3f5", 'rect x="25" y="11" width="22" height="48" rx="1"'),
         ("#d22f27", 'rect x="28" y="15" width="5" height="5" rx="1"'),
         ("#fcea2b", 'rect x="39" y="15" width="5" height="5" rx="1"'),
         ("#5c9e31", 'rect x="28" y="25" width="5" height="5" rx="1"'),
         ("#f4aa41", 'rect x="39" y="25" width="5" height="5" rx="1"'),
         ("#1e50a0", 'rect x="28" y="35" width="5" height="5" rx="1"'),
         ("#ffa7c0", 'rect x="39" y="35" width="5" height="5" rx="1"'),
         ("#ffffff", 'rect x="27" y="51" width="18" height="5" rx="1"')],
        'path d="M33 7.5h6"|circle cx="36" cy="63.5" r="1.5"', transform="rotate(20 36 36)"),
    "black keyboard": _art(  # a black computer keyboard in perspective, rows of grey keys, its cable
        [("#3f3f3f", 'path d="M12 30h48l8 28H4z"'),
         ("#9b9b9a", 'path d="M14 34h44l1.5 5h-47z"'), ("#9b9b9a", 'path d="M11.5 42h49l1.5 5H10z"'),
         ("#9b9b9a", 'path d="M9 50h54l1.5 5h-57z"')],
        'path d="M22 34l-.5 5M30 34v5M38 34v5M46 34l.5 5M19 42l-.5 5M27 42v5M35 42v5M43 42v5M51 42l.5 5"|'
        'path d="M22 50l-.5 5M50 50l.5 5"|path d="M36 30c0-8 6-10 10-14s2-10 8-12"'),
    "sitting mouse": _art(  # a brown mouse sitting up in profile, nose on the left, paws at its chest, a long tail
        [("#ffa7c0", 'path d="M40 58c10 3 18 2 22-4 2-3 1-7-1-9l1.5-1.5c3 3 4 9 1 13-5 7-14 8-24 5z"'),
         ("#a57939", 'circle cx="27" cy="12" r="6"'), ("#ffa7c0", 'circle cx="27" cy="12" r="3.5"'),
         ("#a57939", 'path d="M24 62c-6 0-8-5-7-12 1-9 5-17 12-20 8-3 16 4 17 14 1 8 0 18-6 18z"'),
         ("#a57939", 'path d="M6 24c3-6 10-10 17-10 6 0 10 4 10 9s-4 8-10 8c-7 0-12-3-17-7z"'),
         ("#ffa7c0", 'ellipse cx="19" cy="38" rx="3" ry="2"'), ("#ffa7c0", 'ellipse cx="24" cy="62" rx="6" ry="2"')],
        'path d="M16 21h0"|path d="M6 24h0"|path d="M9 26l-5 2M9 27l-4 4"'),
    "flat remote": _art(  # a grey remote control lying at a slant, seen from above: power, a pad, coloured keys
        [("#9b9b9a", 'rect x="4" y="27" width="64" height="18" rx="7"'),
         ("#d22f27", 'circle cx="12" cy="36" r="2.5"'),
         ("#d0cfce", 'circle cx="25" cy="36" r="6"'),
         ("#d22f27", 'rect x="35" y="33" width="4" height="6" rx="1"'),
         ("#5c9e31", 'rect x="41" y="33" width="4" height="6" rx="1"'),
         ("#fcea2b", 'rect x="47" y="33" width="4" height="6" rx="1"'),
         ("#1e50a0", 'rect x="53" y="33" width="4" height="6" rx="1"')],
        'circle cx="25" cy="36" r="2"|path d="M61 32h0M61 36h0M61 40h0M64.5 34h0M64.5 38h0"',
        transform="rotate(-25 36 36)"),
    "open microwave": _art(  # a black microwave with its door open: the lit inside, a turntable, a keypad
        [("#3f3f3f", 'rect x="16" y="18" width="52" height="38" rx="2"'),
         ("#fcea2b", 'rect x="20" y="22" width="30" height="30"'),
         ("#d0cfce", 'ellipse cx="35" cy="47" rx="12" ry="3"'),
         ("#b1cc33", 'rect x="54" y="23" width="10" height="5"'),
         ("#3f3f3f", 'path d="M16 18L5 13V61L16 56z"'), ("#61b2e4", 'path d="M13 23L8 21V53L13 51z"'),
         ("#3f3f3f", 'path d="M19 56h6v3h-6zM59 56h6v3h-6z"')],
        'path d="M56 33h0M59 33h0M62 33h0M56 37h0M59 37h0M62 37h0M56 41h0M59 41h0M62 41h0"|'
        'circle cx="59" cy="49" r="2.5"'),
    "open oven": _art(  # an oven with its door let down, a loaf baking on the shelf inside, knobs along the top
        [("#ffffff", 'rect x="10" y="8" width="52" height="46" rx="2"'),
         ("#9b9b9a", 'rect x="10" y="8" width="52" height="10"'),
         ("#3f3f3f", 'rect x="16" y="23" width="40" height="27"'),
         ("#a57939", 'path d="M26 42c0-3 4-5 10-5s10 2 10 5v2H26z"'),
         ("#ffffff", 'path d="M16 54h40l6 10H10z"'), ("#61b2e4", 'path d="M21 56h30l3 6H18z"')],
        'circle cx="18" cy="13" r="2"|circle cx="27" cy="13" r="2"|circle cx="45" cy="13" r="2"|'
        'circle cx="54" cy="13" r="2"|path d="M20 44h32"|path d="M30 39l2 2M36 38v2M42 39l-2 2"'),
    "red toaster": _art(  # a rounded red toaster, two slices of toast jumping out of it
        [("#f4aa41", 'path d="M20 26l-2-14c0-3 2-5 5-5.5l8-1c3-.4 5 1.5 5.5 4.5l2 14z"'),
         ("#f4aa41", 'path d="M36 26l2-14c.5-3 2.5-5 5.5-4.5l8 1c3 .5 5 2.5 4.5 5.5l-2 14z"'),
         ("#d22f27", 'rect x="8" y="28" width="56" height="32" rx="14"'),
         ("#d0cfce", 'rect x="20" y="40" width="32" height="8" rx="2"'),
         ("#3f3f3f", 'rect x="64" y="36" width="5" height="6" rx="1"'),
         ("#3f3f3f", 'path d="M14 58h6v4h-6zM52 58h6v4h-6z"')],
        'path d="M24 45h0M36 45h0M48 45h0"'),
    "vanity sink": _art(  # a bathroom basin on a vanity unit: a white bowl on the worktop, a tap, two doors below
        [("#9b9b9a", 'path d="M44 24V14c0-2 1-3 3-3h-9c-2 0-3 1-3 3v3h3v-2h3v9z"'),
         ("#ffffff", 'path d="M18 24h36c0 6-7 10-18 10S18 30 18 24z"'),
         ("#d0cfce", 'path d="M8 34h56v4H8z"'), ("#a57939", 'path d="M11 38h50v24H11z"'),
         ("#3f3f3f", 'path d="M13 62h4v3h-4zM55 62h4v3h-4z"')],
        'path d="M36 38v24"|path d="M32 48v4M40 48v4"'),
    "porcelain vase": _art(  # a white porcelain vase painted in blue: a rim, a flower on its belly, a foot
        [("#ffffff", 'path d="M28 9h16c0 2-2 3-2 5 0 3 12 8 12 22 0 12-6 20-8 24H26c-2-4-8-12-8-24 0-14 12-19 12-22 '
                     '0-2-2-3-2-5z"'),
         ("#1e50a0", 'path d="M27 5h18v4H27z"'), ("#1e50a0", 'path d="M26 60h20v4H26z"'),
         ("#61b2e4", 'circle cx="30" cy="36" r="4"'), ("#61b2e4", 'circle cx="42" cy="36" r="4"'),
         ("#61b2e4", 'circle cx="36" cy="30" r="4"'), ("#61b2e4", 'circle cx="36" cy="42" r="4"'),
         ("#1e50a0", 'circle cx="36" cy="36" r="3"')],
        'path d="M22 50c4 2 8-1 14 1s10 1 14-1"|path d="M31 18h10"'),
    "closed scissors": _art(  # a pair of scissors, shut, lying at a slant: blue handles, the blades together
        [("#d0cfce", 'path d="M33 38L35 7c.2-1.5 1.8-1.5 2 0L39 38z"'),
         ("#1e50a0", 'path d="M33 37l-4 8h5l3-7z"'), ("#1e50a0", 'path d="M39 37l4 8h-5l-3-7z"'),
         ("#1e50a0", 'ellipse cx="28" cy="53" rx="6" ry="9"'), ("#ffffff", 'ellipse cx="28" cy="53" rx="3" ry="5.5"'),
         ("#1e50a0", 'ellipse cx="44" cy="53" rx="6" ry="9"'), ("#ffffff", 'ellipse cx="44" cy="53" rx="3" ry="5.5"'),
         ("#3f3f3f", 'circle cx="36" cy="34" r="2"')],
        'path d="M36 31V10"', transform="rotate(40 36 36)"),
    "pink hair drier": _art(  # a pink hair drier pointing up to the right: round back with its grille, handle
        [("#ffa7c0", 'path d="M29.7 43.2L35 58c.6 2-.4 3.5-2.4 4.1l-2 .6c-2 .6-3.6-.3-4.2-2.3L22 46A12 12 0 0 0 '
                     '29.7 43.2z"'),
         ("#3f3f3f", 'path d="M56 12l8-2 4 13-8 2z"'),
         ("#ffa7c0", 'circle cx="22" cy="34" r="12"'), ("#d0cfce", 'circle cx="22" cy="34" r="7"')],
        'path d="M20 22L56 12M33.9 32.3L60 25"|path d="M17 34h10M22 29v10"|path d="M30 53l5-1.5"',
        fills=(("#ffa7c0", 'path d="M20 22L56 12L60 25L24 35z"'),)),
    "glass of white wine": _art(  # a tall tulip wine glass of white wine
        [("#ffffff", 'path d="M26 6h20c2 8 2 16 0 22-2 4-6 6-10 6s-8-2-10-6c-2-6-2-14 0-22z"'),
         ("#fcea2b", 'path d="M25.2 16h21.6c.6 4.5.3 8.7-.8 12-2 4-6 6-10 6s-8-2-10-6c-1.1-3.3-1.4-7.5-.8-12z"'),
         ("#d0cfce", 'path d="M26 64c0-3 4-4 10-4s10 1 10 4z"')],
        'path d="M36 34v26"|path d="M42 20l1 6"'),
    "wooden fork": _art(  # a fork with a wooden handle at a slant, three tines
        [("#d0cfce", 'path d="M30 6h3v14h1.5V6h3v14H39V6h3v16c0 4-2.5 6-4 7v5h-4v-5c-1.5-1-4-3-4-7z"'),
         ("#a57939", 'path d="M33 34h6l1 28c0 2-2 3-4 3s-4-1-4-3z"')],
        'path d="M36 44h0M36 54h0"', transform="rotate(30 36 36)"),
    "half-peeled banana": _art(  # a banana standing, its peel pulled half down in three flaps
        [("#fcea2b", 'path d="M30 28h12c2 12 0 24-4 32-1 2-2 3-4 3s-3-1-3-3c1-10 0-22-1-32z"'),
         ("#fcf3c8", 'path d="M31 28c-1-10 1-18 5-22 4 4 6 12 5 22z"'),
         ("#fcea2b", 'path d="M30 28c-7 2-12 8-14 16 4-4 8-7 14-10z"'),
         ("#fcea2b", 'path d="M42 28c7 2 12 8 13 17-4-5-8-8-13-11z"'),
         ("#a57939", 'path d="M33 62h4v4h-4z"')],
        'path d="M36 34v16"'),
    "halved apple": _art(  # an apple cut in half: red skin round the white flesh, two pips, its stalk and a leaf
        [("#6a462f", 'path d="M34.5 15l-1-8h2.5l1 8z"'), ("#5c9e31", 'path d="M37 10c3-4 8-5 12-3-2 4-7 6-12 3z"'),
         ("#d22f27", 'path d="M36 15c-8-4-22-2-24 14-2 14 8 30 16 30 4 0 6-2 8-2s4 2 8 2c8 0 18-16 16-30-2-16-16-18-'
                     '24-14z"'),
         ("#fcf3c8", 'path d="M36 19c-7-3-18-1-20 11-2 12 7 24 13 24 3 0 5-2 7-2s4 2 7 2c6 0 15-12 13-24-2-12-13-14-'
                     '20-11z"'),
         ("#f1e0a0", 'path d="M36 26c-4 4-6 8-6 12s2 8 6 10c4-2 6-6 6-10s-2-8-6-12z"'),
         ("#6a462f", 'path d="M34 36c-1 2-1 4 0 5 1-1 1-3 0-5z"'),
         ("#6a462f", 'path d="M38 36c-1 2-1 4 0 5 1-1 1-3 0-5z"')],
        'path d="M36 19v7"'),
    "sub sandwich": _art(  # a long sandwich roll from the side: lettuce, tomato and cheese between the halves
        [("#f4aa41", 'path d="M6 34c0-6 6-10 14-10h32c8 0 14 4 14 10z"'),
         ("#5c9e31", 'path d="M4 34h64l-2 4H6z"'), ("#d22f27", 'path d="M7 38h58v4H7z"'),
         ("#fcea2b", 'path d="M7 42h58l-4 3H11z"'),
         ("#f4aa41", 'path d="M7 45h58c0 5-4 8-10 8H17c-6 0-10-3-10-8z"')],
        'path d="M22 28l4-1M34 27l4-1M46 28l4-1"'),
    "orange wedge": _art(  # a wedge cut from an orange: the rind below, the juicy segments above
        [("#e27022", 'path d="M6 30h60c0 16-13 28-30 28S6 46 6 30z"'),
         ("#ffffff", 'path d="M10 30h52c0 13-11 24-26 24S10 43 10 30z"'),
         ("#f4aa41", 'path d="M13 30h46c0 11-10 21-23 21S13 41 13 30z"')],
        'path d="M36 30v21M36 30L20 45M36 30L52 45M36 30L14 36M36 30l22 6"'),
    "broccoli spear": _art(  # a head of broccoli on a long pale stalk, lying at a slant
        [("#b1cc33", 'path d="M32 34h8l1 28c0 2-2 3-5 3s-5-1-5-3z"'),
         ("#5c9e31", 'path d="M18 34c-6-1-9-7-6-12 2-3 5-4 8-3 0-6 6-10 12-9 3-4 9-4 12 0 6-1 12 3 12 9 3-1 6 0 8 3 '
                     '3 5 0 11-6 12z"')],
        'path d="M20 26c2-2 5-2 7 0M31 20c2-2 5-2 7 0M44 21c2-2 5-2 7 0M36 28c2-2 5-2 7 0M26 31c2-1 4-1 5 1M50 '
        '30c2-1 4-1 5 1"|path d="M36 38v12"', transform="rotate(-35 36 36)"),
    "bunch of carrots": _art(  # three carrots tied in a bunch by their leaves, tips down
        [("#5c9e31", 'path d="M30 20c-4-6-6-12-5-17 4 3 7 9 7 16z"'),
         ("#5c9e31", 'path d="M36 19c-1-6 0-12 3-16 3 4 3 10 0 16z"'),
         ("#5c9e31", 'path d="M42 20c1-7 5-12 9-14 0 5-3 11-7 15z"'),
         ("#f4aa41", 'path d="M20 24c0-3 2-5 5-4 3 1 4 3 4 6l-5 34c-.5 2-2 2-2.5 0z"'),
         ("#f4aa41", 'path d="M44 24c0-3 3-4 6-3 3 1 4 4 3 7l-11 32c-.8 2-2.3 1.6-2.4-.3z"'),
         ("#e27022", 'path d="M30 23c0-3 3-4 6-4s6 1 6 4l-4 40c-.3 2-3.7 2-4 0z"'),
         ("#d22f27", 'path d="M29 17h14v4H29z"')],
        'path d="M33 32l3 1M34 42l3 1M35 52l3 1"'),
    "mustard hot dog": _art(  # a hot dog from the side: the sausage longer than its bun, a zigzag of mustard
        [("#d22f27", 'path d="M6 34c0-3 2-5 5-5h50c3 0 5 2 5 5s-2 5-5 5H11c-3 0-5-2-5-5z"'),
         ("#f4aa41", 'path d="M12 36h48c0 7-4 12-10 12H22c-6 0-10-5-10-12z"'),
         ("#fcea2b", 'path d="M15 31l4-3 4 3 4-3 4 3 4-3 4 3 4-3 4 3 4-3 4 3 4-3 2 1.5-4 3-4-3-4 3-4-3-4 3-4-3-4 3'
                     '-4-3-4 3-4-3-4 3z"')],
        'path d="M12.3 29.5c.7-4 4.7-5.5 9.7-5.5h28c5 0 9 1.5 9.7 5.5"|path d="M20 42c6 2 26 2 32 0"',
        fills=(("#f4aa41", 'path d="M12 32c0-6 4-8 10-8h28c6 0 10 2 10 8z"'),)),
    "chocolate donut": _art(  # a ring doughnut seen from above: chocolate icing and coloured sprinkles
        [("#f4aa41", 'circle cx="36" cy="36" r="28"'), ("#6a462f", 'path d="M36 12c13 0 24 10 24 23 0 4-3 5-5 3-2 '
                                                         '4-6 5-8 2-3 5-9 6-12 2-4 4-10 3-12-2-3 2-7 1-8-3-2 2-5 '
                                                         '0-5-3 0-13 11-22 26-22z"'),
         ("#ffffff", 'circle cx="36" cy="35" r="8"')],
        'path d="M22 22l3 1M30 16l1 3M44 17l-2 2M52 26l-3 1M20 31l2 2M50 33l2-2M27 39l2 1M45 40l-2 1"'),
    # --- third pictures for the COCO animals, vehicles, street furniture, bags and sports things ---
    "grazing horse": _art(  # a dark bay horse grazing, head down to the grass on the left
        [("#3f3f3f", 'path d="M61 29c5 2 7 10 5 21-3-4-5-10-6-16z"'),
         ("#6a462f", _GRAZER_LEGS), ("#3f3f3f", _GRAZER_HOOVES),
         ("#6a462f", 'path d="M9 45l1-6 4 4z"'),
         ("#6a462f", _GRAZER),
         ("#3f3f3f", 'path d="M10 45C13 37 18 30 25 26.8l1.6 2.6C20 32 15.6 38 13 46.5z"')],
        'path d="M9.5 51h0"|path d="M5.5 58.5h1.5"'),
    "grazing zebra": _art(  # a zebra grazing, head down on the left: white with black stripes, an upright mane
        [("#3f3f3f", 'path d="M61 29c4 2 5 8 4 16l-3-1c0-5-1-10-2-13z"'),
         ("#ffffff", _GRAZER_LEGS), ("#3f3f3f", _GRAZER_HOOVES),
         ("#ffffff", 'path d="M9 45l1-6 4 4z"'),
         ("#ffffff", _GRAZER),
         ("#3f3f3f", 'path d="M10 45C13 37 18 30 25 26.8l1.6 2.6C20 32 15.6 38 13 46.5z"')],
        'path d="M9.5 51h0"|path d="M5.5 58.5h1.5"|path d="M13 50l6-3M17 42l5 3M20 36l5 4M24 31l4 5"|'
        'path d="M33 26c-1 6-1 12 1 18M40 25c-1 7-1 13 1 19M47 25c-1 7-1 13 1 19M54 26c-1 6-1 11 0 17"|'
        'path d="M24 48h4M24 54h4M30 48h4M30 54h4M47 48h4M47 54h4M53 48h4M53 54h4"'),
    "trumpeting elephant": _art(  # an elephant in profile, head on the left, its trunk raised and curled
        [("#9b9b9a", 'path d="M26 47h8v15h-8zM36 47h7v15h-7zM47 47h7v15h-7zM55 47h7v15h-7z"'),
         ("#9b9b9a", 'path d="M24 16C30 15 36 19 42 20C54 19 63 25 64 34C65 40 63 46 60 47H26C22 47 19 44 18 40'
                     'C16 39 13 37 11 34C6 28 3 18 4 11C5 6 9 4 12 5C14 6 15 8 14 10C13 11 12 11 11.5 10'
                     'C10 14 11 19 15 24C17 19 20 16 24 16z"'),
         ("#d0cfce", 'path d="M26 20C34 18 38 26 36 33C34 39 29 41 25 39C28 33 28 26 26 20z"'),
         ("#ffffff", 'path d="M16 34C12 37 9 37 7 35C9 39 14 40 18 37z"')],
        'path d="M20.5 26h0"|path d="M63 32c2 3 3 6 2 10"|path d="M9 34c1.5 2 4 3 7 3"'),
    "walking giraffe": _art(  # a giraffe walking, its neck reaching forward on the left, brown patches
        [("#f1b31c", 'path d="M35 41l3 1-4 22h-3zM41 42h3v22h-3zM50 42h3l3 22h-3zM55 41h3v23h-3z"'),
         ("#f1b31c", 'path d="M19 8C14 6 8 8 5 11C4 13 5 15 7 15H13L33 36C34 40 38 43 44 43H50C56 43 60 40 60 35'
                     'C60 30 55 27 48 27H44L21 11C21 10 20 9 19 8z"'),
         ("#a57939", 'path d="M37 31l5-1 2 4-3 4-4-2zM46 30l5 0 1 4-3 3-4-2zM44 38l5-1 2 3-2 2h-5z'
                     'M54 34l4 1v4l-3 1-2-3z"'),
         ("#a57939", 'path d="M18 16l3-2 3 2-1 3-3 0zM24 22l3-1 3 2-1 3-3 0zM30 28l3-1 2 3-2 2-3-1z"'),
         ("#3f3f3f", 'path d="M31 64h3v2h-3zM41 64h3v2h-3zM53 64h3v2h-3zM55 64h3v2h-3z"')],
        'path d="M12 11h0"|path d="M59 33c3 3 4 7 3 13"|path d="M18 8l-1-5M21 9l2-5"'),
    "walking bear": _art(  # a brown bear walking on all fours, head low on the left, a hump at the shoulders
        [("#6a462f", 'path d="M31 46h6v13h-6zM53 46h6v13h-6z"'),
         ("#a57939", 'path d="M22 46h8v13c0 1-1 2-2 2h-6zM44 46h8v13c0 1-1 2-2 2h-6z"'),
         ("#a57939", 'path d="M4 30L10 27C12 24 15 22 19 22C24 18 33 15 42 19C52 18 61 22 64 31C66 37 64 44 60 46H24'
                     'C21 46 20 43 20 40C17 39 14 38 11 38L4 36C2 35 2 31 4 30z"'),
         ("#f4aa41", 'path d="M10 27.5L4 30C2.5 31 2.5 35 4 36l7 2c-1-3-1-7-1-10.5z"'),
         ("#a57939", 'circle cx="18" cy="21.5" r="3.5"'), ("#3f3f3f", 'circle cx="3.8" cy="33" r="1.6"')],
        'path d="M14 28.5h0"|path d="M20 40c1-4 1-8-1-12"'),
    "bmx bike": _art(  # a BMX bike from the side: small thick wheels, a low frame, high handlebars on the left
        [("#3f3f3f", 'circle cx="16" cy="48" r="11"'), ("#61b2e4", 'circle cx="16" cy="48" r="6.5"'),
         ("#3f3f3f", 'circle cx="55" cy="48" r="11"'), ("#61b2e4", 'circle cx="55" cy="48" r="6.5"'),
         ("#3f3f3f", 'path d="M39 28h10c1.5 0 2.5 1 2.5 2s-1 2-2.5 2H41c-1.5 0-2.5-1-2.5-2z"'),
         ("#d22f27", 'circle cx="36" cy="48" r="4"')],
        'path d="M55 48H36L43 32M36 48L21 34L44 35L55 48M21 34L16 48M21 34l2-12M17 22h10M19 17l3 5"|'
        'circle cx="16" cy="48" r="1.5"|circle cx="55" cy="48" r="1.5"|path d="M36 48l3 5"'),
    "dirt bike": _art(  # a motocross bike from the side: knobby tyres, high fenders, a number plate, front left
        [("#3f3f3f", 'circle cx="15" cy="50" r="11"'), ("#9b9b9a", 'circle cx="15" cy="50" r="4"'),
         ("#3f3f3f", 'circle cx="57" cy="50" r="11"'), ("#9b9b9a", 'circle cx="57" cy="50" r="4"'),
         ("#9b9b9a", 'path d="M30 36h12v11H30z"'),
         ("#e27022", 'path d="M6 36c2-4 7-6 12-5l-1 3c-4 0-7 1-9 3z"'),
         ("#e27022", 'path d="M26 30h26l12 -2c1 0 2 1 1 2l-10 8H28z"'),
         ("#3f3f3f", 'path d="M30 26h22c1 0 2 1 2 2v2H29v-2c0-1 0-2 1-2z"'),
         ("#ffffff", 'path d="M17 18h6l2 10h-8z"')],
        'path d="M22 22L15 50M21 18l-1-4M17 14h7"|path d="M42 44L57 50"|path d="M36 38l20 4"|'
        'path d="M7 40l-2-1M6 46h-2M8 57l-2 1M23 57l2 1M24 45l2-1M49 57l-2 1M65 45l2-1M64 57l2 1"'),
    "green park bench": _art(  # a park bench from the front: green slats, black cast-iron ends and armrests
        [("#3f3f3f", 'path d="M9 12h4v50H9zM59 12h4v50h-4z"'),
         ("#5c9e31", 'path d="M13 14h46v5H13zM13 21h46v5H13zM13 28h46v5H13z"'),
         ("#5c9e31", 'path d="M7 36h58v5H7z"'),
         ("#3f3f3f", 'path d="M4 28c0-1 1-2 2-2h7v4H8v6H4z"'), ("#3f3f3f", 'path d="M68 28c0-1-1-2-2-2h-7v4h5v6h4z"'),
         ("#3f3f3f", 'path d="M13 41h3v6l-3 3zM59 41h-3v6l3 3z"')],
        'path d="M7 62h8M57 62h8"'),
    "traffic light with visors": _art(  # a traffic light on a yellow back plate, a visor over each lamp
        [("#f1b31c", 'rect x="20" y="4" width="32" height="64" rx="3"'),
         ("#3f3f3f", 'rect x="25" y="8" width="22" height="56" rx="3"'),
         ("#d22f27", 'circle cx="36" cy="19" r="6"'), ("#f4aa41", 'circle cx="36" cy="36" r="6"'),
         ("#5c9e31", 'circle cx="36" cy="53" r="6"')],
        'path d="M29 16c0-5 3-8 7-8s7 3 7 8M29 33c0-5 3-8 7-8s7 3 7 8M29 50c0-5 3-8 7-8s7 3 7 8"'),
    "silver hydrant": _art(  # a tall slim silver fire hydrant with a red cap and red outlets
        [("#d22f27", 'rect x="33" y="5" width="6" height="5"'),
         ("#d22f27", 'path d="M26 19c0-6 4-9 10-9s10 3 10 9z"'),
         ("#d22f27", 'rect x="19" y="27" width="7" height="8"'), ("#d22f27", 'rect x="46" y="27" width="7" height="8"'),
         ("#d0cfce", 'rect x="26" y="19" width="20" height="39"'),
         ("#9b9b9a", 'rect x="24" y="19" width="24" height="4"'),
         ("#d22f27", 'circle cx="36" cy="39" r="5"'), ("#9b9b9a", 'rect x="22" y="58" width="28" height="6"')],
        'path d="M26 50h20"|circle cx="36" cy="39" r="1.5"'),
    "pay station": _art(  # a parking pay station: a "P" sign on top, a screen, keys, a ticket slot, on a foot
        [("#3f3f3f", 'rect x="29" y="52" width="14" height="10"'),
         ("#3f3f3f", 'rect x="24" y="62" width="24" height="4"'),
         ("#9b9b9a", 'rect x="20" y="13" width="32" height="39" rx="3"'),
         ("#1e50a0", 'rect x="24" y="2" width="24" height="11" rx="2"'),
         ("#92d3f5", 'rect x="25" y="17" width="22" height="10"'),
         ("#ffffff", 'rect x="25" y="43" width="12" height="4"')],
        'path d="M33 10.5V4.5h3.5c1.5 0 2.5 1 2.5 2.5S38 9.5 36.5 9.5H33"|'
        'path d="M27 32h0M31 32h0M35 32h0M27 36h0M31 36h0M35 36h0M27 40h0M31 40h0M35 40h0"|'
        'path d="M42 32h4M42 37h4"'),
    "hiking rucksack": _art(  # a tall hiking rucksack from the front: a rolled mat on top, a lid, a pocket, straps
        [("#5c9e31", 'path d="M20 24c0-5 4-9 9-9h14c5 0 9 4 9 9v36c0 3-2 5-5 5H25c-3 0-5-2-5-5z"'),
         ("#d22f27", 'rect x="15" y="5" width="42" height="10" rx="5"'),
         ("#b1cc33", 'path d="M20 24c0-5 4-9 9-9h14c5 0 9 4 9 9v7H20z"'),
         ("#b1cc33", 'path d="M26 42h20v16c0 2-1 3-3 3H29c-2 0-3-1-3-3z"')],
        'path d="M25 5v10M47 5v10"|path d="M30 31v6M42 31v6"|path d="M26 48h20"|'
        'path d="M20 28c-5 10-5 22 0 32M52 28c5 10 5 22 0 32"'),
    "blue suitcase": _art(  # a hard blue suitcase lying on its long side: a handle on top, two latches
        [("#3f3f3f", 'path d="M28 22v-6c0-2 1-3 3-3h10c2 0 3 1 3 3v6h-3v-6H31v6z"'),
         ("#61b2e4", 'rect x="6" y="22" width="60" height="38" rx="5"'),
         ("#d0cfce", 'rect x="15" y="25" width="7" height="5" rx="1"'),
         ("#d0cfce", 'rect x="50" y="25" width="7" height="5" rx="1"'),
         ("#3f3f3f", 'path d="M10 60h6v3h-6zM56 60h6v3h-6z"')],
        'path d="M6 33h9M22 33h28M57 33h9"'),
    "bow tie": _art(  # a red bow tie
        [("#d22f27", 'path d="M33 36L10 23C7.5 21.5 6 23 6 26v20c0 3 1.5 4.5 4 3z"'),
         ("#d22f27", 'path d="M39 36l23-13c2.5-1.5 4-0 4 3v20c0 3-1.5 4.5-4 3z"'),
         ("#ea5a47", 'rect x="30" y="29" width="12" height="14" rx="3"')],
        'path d="M12 30l12 6-12 6M60 30l-12 6 12 6"'),
    "flying frisbee": _art(  # a red frisbee in flight, tilted, a ridge on its top, lines behind it
        [("#ea5a47", 'ellipse cx="36" cy="32" rx="28" ry="10"')],
        'path d="M8 32v5a28 10 0 0 0 56 0v-5"|ellipse cx="36" cy="32" rx="18" ry="6"|path d="M40 56l20-5M48 61l16-4"',
        transform="rotate(-15 36 36)", fills=(("#d22f27", 'path d="M8 32v5a28 10 0 0 0 56 0v-5z"'),)),
    "skis lying flat": _art(  # a pair of skis lying side by side, tips curled up on the left, bindings
        [("#61b2e4", 'path d="M12 26h53c2 0 3 1 3 3s-1 3-3 3H12c-5 0-8-3-9-7 0-1 1-2 2-1 1 2 4 2 7 2z"'),
         ("#61b2e4", 'path d="M12 40h53c2 0 3 1 3 3s-1 3-3 3H12c-5 0-8-3-9-7 0-1 1-2 2-1 1 2 4 2 7 2z"'),
         ("#3f3f3f", 'rect x="33" y="24" width="12" height="10" rx="2"'),
         ("#3f3f3f", 'rect x="33" y="38" width="12" height="10" rx="2"')],
        'path d="M6 56l60-4M8 60l58-4"|circle cx="12" cy="55.6" r="1.8"|circle cx="14" cy="59.6" r="1.8"'),
    "tilted snowboard": _art(  # a snowboard at a slant, a red band across, two bindings
        [("#fcea2b", 'path d="M14 26h44c6 0 10 4 10 10s-4 10-10 10H14C8 46 4 42 4 36s4-10 10-10z"'),
         ("#d22f27", 'path d="M30 26h12v20H30z"'),
         ("#3f3f3f", 'rect x="14" y="29" width="10" height="14" rx="2"'),
         ("#3f3f3f", 'rect x="48" y="29" width="10" height="14" rx="2"')],
        transform="rotate(-30 36 36)"),
    "longboard from above": _art(  # a skateboard deck seen from above: black grip tape, wheels at the corners
        [("#fcea2b", 'rect x="14" y="25" width="7" height="5" rx="1"'),
         ("#fcea2b", 'rect x="51" y="25" width="7" height="5" rx="1"'),
         ("#fcea2b", 'rect x="14" y="42" width="7" height="5" rx="1"'),
         ("#fcea2b", 'rect x="51" y="42" width="7" height="5" rx="1"'),
         ("#3f3f3f", 'path d="M12 28h48c6 0 9 4 9 8s-3 8-9 8H12c-6 0-9-4-9-8s3-8 9-8z"'),
         ("#d0cfce", 'circle cx="17.5" cy="33" r="1.3"'), ("#d0cfce", 'circle cx="17.5" cy="39" r="1.3"'),
         ("#d0cfce", 'circle cx="54.5" cy="33" r="1.3"'), ("#d0cfce", 'circle cx="54.5" cy="39" r="1.3"')]),
    "finned surfboard": _art(  # a white shortboard seen from below, nose up: a blue band, three fins at the tail
        [("#ffffff", 'path d="M36 4C44 14 47 30 46 46C45 56 42 62 36 64C30 62 27 56 26 46C25 30 28 14 36 4z"'),
         ("#61b2e4", 'path d="M27.5 24h17c.5 2 .8 4 1 6h-19c.2-2 .5-4 1-6z"'),
         ("#3f3f3f", 'path d="M34 59l2-10 2 10z"'), ("#3f3f3f", 'path d="M29 54l1-7 2 6z"'),
         ("#3f3f3f", 'path d="M43 54l-1-7-2 6z"')],
        'path d="M36 8v16M36 30v17"'),
    "aluminium bat": _art(  # a silver metal baseball bat at a slant, black grip tape, a knob
        [("#d0cfce", 'path d="M33 62V46c0-6-2-10-2-18V10c0-3 2-5 5-5s5 2 5 5v18c0 8-2 12-2 18v16z"'),
         ("#3f3f3f", 'path d="M33 48h6v14h-6z"'), ("#3f3f3f", 'ellipse cx="36" cy="63.5" rx="5" ry="2.5"')],
        'path d="M32 16h8"', transform="rotate(-35 36 36)"),
    "catcher mitt": _art(  # a round catcher's mitt with a baseball in its pocket
        [("#a57939", 'path d="M8 36c-2-6 0-12 5-12 3 0 5 3 5 6l2 14c-5 0-10-3-12-8z"'),
         ("#6a462f", 'path d="M14 40C10 24 20 10 36 10S62 22 60 38C58 52 48 62 34 62 24 62 16 54 14 40z"'),
         ("#a57939", 'ellipse cx="38" cy="36" rx="16" ry="15"'),
         ("#ffffff", 'circle cx="38" cy="35" r="9"'), ("#6a462f", 'path d="M24 56h24v6H24z"')],
        'path d="M31 29c3 3 3 9 0 12M45 29c-3 3-3 9 0 12"|path d="M22 14l2 3M30 11l1 3M42 11l-1 3M50 14l-2 3"'),
    "blue tennis racket": _art(  # a blue tennis racket at a slant: an open throat, a black grip
        [("#3f3f3f", 'rect x="33" y="45" width="6" height="22" rx="2"'),
         ("#1e50a0", 'ellipse cx="36" cy="22" rx="15" ry="19"'), ("#ffffff", 'ellipse cx="36" cy="22" rx="11" ry="15"'),
         ("#1e50a0", 'path d="M29 39l4 6h6l4-6-2-1-3.5 4.5h-3L31 38z"')],
        'path d="M31 9v26M36 7v30M41 9v26M26 15h20M25 22h22M26 29h20"|path d="M33 52h6M33 57h6M33 62h6"',
        transform="rotate(35 36 36)"),
    "standing teddy bear": _art(  # a honey-coloured teddy bear standing, arms out, a blue ribbon
        [("#f4aa41", 'circle cx="26" cy="9" r="5"'), ("#f4aa41", 'circle cx="46" cy="9" r="5"'),
         ("#f4aa41", 'path d="M27 52h7v10c0 2-1 3-3 3h-4c-2 0-3-1-3-3z"'),
         ("#f4aa41", 'path d="M38 52h7v10c0 2-1 3-3 3h-4c-2 0-3-1-3-3z"'),
         ("#f4aa41", 'path d="M27 30L14 37c-2 1.2-2.5 3.5-1 5s3.5 1.5 5 .5L27 37z"'),
         ("#f4aa41", 'path d="M45 30l13 7c2 1.2 2.5 3.5 1 5s-3.5 1.5-5 .5L45 37z"'),
         ("#f4aa41", 'ellipse cx="36" cy="41" rx="12" ry="14"'),
         ("#fcea2b", 'ellipse cx="36" cy="44" rx="6" ry="7"'),
         ("#f4aa41", 'circle cx="36" cy="18" r="11"'), ("#fcea2b", 'ellipse cx="36" cy="23" rx="5" ry="3.5"'),
         ("#61b2e4", 'path d="M30 29l6 3 6-3v6l-6-3-6 3z"')],
        'path d="M31.5 15h0M40.5 15h0"|path d="M35 21.5h2"|circle cx="26" cy="9" r="2"|circle cx="46" cy="9" r="2"'),
    # --- second pictures for less frequent labels ---
    "framed landscape": _art(  # a framed picture of hills and the sun, hung on a wire
        [("#a57939", 'rect x="8" y="12" width="56" height="44"'),
         ("#92d3f5", 'rect x="13" y="17" width="46" height="34"'),
         ("#5c9e31", 'path d="M13 51l14-18 8 10 6-6 18 14z"'), ("#fcea2b", 'circle cx="48" cy="26" r="4"')],
        'path d="M20 12l16-8 16 8"'),
    "bunch of grapes": _art(  # a bunch of purple grapes with a leaf
        [("#5c9e31", 'path d="M36 10c4-6 12-6 16-2-4 4-12 4-16 2z"'),
         ("#b399c8", 'circle cx="27" cy="20" r="5.5"'), ("#b399c8", 'circle cx="36" cy="20" r="5.5"'),
         ("#b399c8", 'circle cx="45" cy="20" r="5.5"'), ("#b399c8", 'circle cx="31.5" cy="29" r="5.5"'),
         ("#b399c8", 'circle cx="40.5" cy="29" r="5.5"'), ("#b399c8", 'circle cx="27" cy="38" r="5.5"'),
         ("#b399c8", 'circle cx="36" cy="38" r="5.5"'), ("#b399c8", 'circle cx="45" cy="38" r="5.5"'),
         ("#b399c8", 'circle cx="31.5" cy="47" r="5.5"'), ("#b399c8", 'circle cx="40.5" cy="47" r="5.5"'),
         ("#b399c8", 'circle cx="36" cy="56" r="5.5"')],
        'path d="M36 14V6"'),
    "strawberry": _art(  # a strawberry with its green leaves and seeds
        [("#d22f27", 'path d="M36 62c-12-6-20-18-20-30 0-6 6-10 20-10s20 4 20 10c0 12-8 24-20 30z"'),
         ("#5c9e31", 'path d="M22 22l6-8 4 6 4-8 4 8 4-6 6 8c-4 3-10 4-14 4s-10-1-14-4z"')],
        'path d="M28 33h0M36 31h0M44 33h0M30 41h0M40 41h0M35 49h0M42 48h0M26 40h0"'),
    "pear": _art(  # a green pear with its stalk and a leaf
        [("#5c9e31", 'path d="M38 8c4-4 9-4 12-1-4 3-8 3-12 1z"'),
         ("#b1cc33", 'path d="M36 10c4 0 5 6 6 12 2 8 12 14 12 26 0 10-8 16-18 16s-18-6-18-16c0-12 10-18 12-26 1-6 '
                     '2-12 '
                     '6-12z"')],
        'path d="M36 10c0-3 1-5 3-6"'),
    "whole watermelon": _art(  # a whole striped watermelon
        [("#5c9e31", 'ellipse cx="36" cy="38" rx="28" ry="20"')],
        'path d="M20 22c-4 10-4 22 0 32M30 18.5c-2 12-2 27 0 39M42 18.5c2 12 2 27 0 39M52 22c4 10 4 22 0 32"|'
        'path d="M36 18v-4"'),
    "chocolate chip cookie": _art(  # a round cookie with chocolate chips
        [("#f4aa41", 'circle cx="36" cy="36" r="24"'), ("#6a462f", 'circle cx="28" cy="28" r="2.5"'),
         ("#6a462f", 'circle cx="42" cy="26" r="2.5"'), ("#6a462f", 'circle cx="46" cy="40" r="2.5"'),
         ("#6a462f", 'circle cx="30" cy="45" r="2.5"'), ("#6a462f", 'circle cx="38" cy="36" r="2.5"')]),
    "wrapped gift": _art(  # a gift box wrapped with a ribbon and a bow
        [("#d22f27", 'rect x="12" y="30" width="48" height="32"'),
         ("#ea5a47", 'rect x="9" y="22" width="54" height="9"'),
         ("#fcea2b", 'rect x="32" y="22" width="8" height="40"'),
         ("#fcea2b", 'path d="M36 22c-8-10-18-8-14-2 2 3 8 3 14 2z"'),
         ("#fcea2b", 'path d="M36 22c8-10 18-8 14-2-2 3-8 3-14 2z"')]),
    "step ladder": _art(  # a step ladder seen from the front, narrowing to its top
        [("#9b9b9a", 'path d="M18 64L26 6h4l-6 58z"'), ("#9b9b9a", 'path d="M54 64L46 6h-4l6 58z"'),
         ("#d0cfce", 'path d="M28.8 17h14.4v3H28.8zM27.5 29h17v3h-17zM26.3 41h19.4v3H26.3zM25 53h22v3H25z"'),
         ("#d22f27", 'path d="M24 3h24v5H24z"')]),
    "push broom": _art(  # a push broom: a long handle on a wide head of bristles
        [("#f4aa41", 'path d="M34 50L46 4h4L40 50z"'), ("#a57939", 'rect x="10" y="50" width="52" height="8"'),
         ("#3f3f3f", 'rect x="12" y="58" width="48" height="6"')],
        'path d="M18 58v6M24 58v6M30 58v6M36 58v6M42 58v6M48 58v6M54 58v6"'),
    "pig": _art(  # a pink pig in profile, snout on the left, a curly tail
        [("#ffa7c0", 'path d="M20 22l6-8 3 9z"'), ("#ffa7c0", 'circle cx="20" cy="32" r="10"'),
         ("#ffa7c0", 'ellipse cx="11" cy="34" rx="4" ry="5"')],
        'path d="M27 26.1A20 13 0 1 1 22 41.7"|path d="M26 45.3V60h4V47.3M32 47.9V60h4V48.7M46 48.4V60h4V47.3M52 '
        '46.4V60h4V43.8"|path d="M18 28h0"|path d="M10 32v3M13 32v3"|path d="M60 32c4-2 6 2 3 4-3 1-2-5 2-4"',
        fills=(("#ffa7c0", 'path d="M26 40h4v20h-4zM32 40h4v20h-4zM46 40h4v20h-4zM52 40h4v20h-4z"'),
               ("#ffa7c0", 'ellipse cx="40" cy="36" rx="20" ry="13"'))),
    "penguin": _art(  # a penguin standing, seen from the front
        [("#3f3f3f", 'ellipse cx="36" cy="38" rx="16" ry="24"'), ("#ffffff", 'ellipse cx="36" cy="43" rx="10" ry="18"'),
         ("#ffffff", 'circle cx="31" cy="22" r="2.5"'), ("#ffffff", 'circle cx="41" cy="22" r="2.5"'),
         ("#f4aa41", 'path d="M33 27h6l-3 4z"'), ("#f4aa41", 'path d="M26 61h8l-2 3h-6zM38 61h8l2 3h-6z"')],
        'path d="M20 34c-6 6-8 14-6 18 3-2 6-8 7-14M52 34c6 6 8 14 6 18-3-2-6-8-7-14"|path d="M31 22h0M41 22h0"',
        fills=(("#3f3f3f", 'path d="M20 34c-6 6-8 14-6 18 3-2 6-8 7-14zM52 34c6 6 8 14 6 18-3-2-6-8-7-14z"'),)),
    "garden snail": _art(  # a snail crawling to the left, a spiral shell on its back
        [("#d0cfce", 'path d="M4 54c2-6 8-8 14-8h30c6 0 10 3 12 8z"'), ("#f4aa41", 'circle cx="38" cy="30" r="16"')],
        'path d="M38 30c0-3 4-3 4 0 0 5-8 6-9 0-1-8 10-11 14-4 4 8-4 16-12 14"|path d="M9 46L6 36M13 46l1-10"|'
        'circle cx="6" cy="35" r="1.5"|circle cx="14" cy="35" r="1.5"'),
    "blue teapot": _art(  # a round teapot: spout on the left, handle on the right, a lid with a knob
        [("#1e50a0", 'path d="M54 28c8 0 10 6 10 10s-4 10-10 12v-4c4-1 6-4 6-8s-2-6-6-6z"'),
         ("#61b2e4", 'path d="M18 30c0-8 8-12 18-12s18 4 18 12v14c0 8-8 14-18 14s-18-6-18-14z"'),
         ("#1e50a0", 'path d="M28 18c0-4 4-6 8-6s8 2 8 6z"'), ("#1e50a0", 'circle cx="36" cy="10" r="2.5"')],
        'path d="M18 36l-12-8 2 6 10 10"',
        fills=(("#61b2e4", 'path d="M18 36l-12-8 2 6 10 10z"'),)),
    "pedal bin": _art(  # a pedal bin with its lid shut
        [("#9b9b9a", 'path d="M20 20h32l-3 42H23z"'), ("#3f3f3f", 'path d="M18 14h36v6H18z"'),
         ("#3f3f3f", 'path d="M30 62h12v3H30z"')],
        'path d="M32 14c0-3 8-3 8 0"|path d="M30 26v30M36 26v30M42 26v30"'),
    "potted cactus": _art(  # a cactus with two arms in a flower pot
        [("#5c9e31", 'path d="M30 34h-4c-2 0-3-1-3-3v-8c0-2 1-3 2-3s2 1 2 3v6h3z"'),
         ("#5c9e31", 'path d="M42 28h4v-6c0-2 1-3 2-3s2 1 2 3v8c0 2-1 3-3 3h-5z"'),
         ("#5c9e31", 'path d="M30 44V18c0-4 3-6 6-6s6 2 6 6v26z"'),
         ("#ea5a47", 'path d="M24 48h24l-3 16H27z"'), ("#d22f27", 'path d="M22 44h28v5H22z"')],
        'path d="M34 20v4M38 28v4M34 36v4"'),
    "spread butterfly": _art(  # a butterfly seen from above, wings spread
        [("#f4aa41", 'path d="M36 30c-6-12-20-18-26-12-4 6 4 16 26 16z"'),
         ("#f4aa41", 'path d="M36 30c6-12 20-18 26-12 4 6-4 '
                                                                               '16-26 16z"'),
         ("#fcea2b", 'path d="M36 34c-14 0-22 6-18 14 4 6 12 2 18-10z"'),
         ("#fcea2b", 'path d="M36 34c14 0 22 6 18 14-4 6-12 '
                                                                              '2-18-10z"'),
         ("#3f3f3f", 'ellipse cx="36" cy="34" rx="2.5" ry="12"')],
        'path d="M35 23c-2-5-5-8-8-9M37 23c2-5 5-8 8-9"|circle cx="20" cy="22" r="2.5"|circle cx="52" cy="22" r="2.5"'),
    "pint of beer": _art(  # a pint glass of beer with a head of foam
        [("#f1b31c", 'path d="M22 14h28l-3 48H25z"'),
         ("#ffffff", 'path d="M21 18c-2-6 3-9 8-7 2-4 9-4 11 0 5-2 10 1 11 7z"')],
        'path d="M32 30h0M38 38h0M34 46h0M40 52h0"'),
    "leather briefcase": _art(  # a brown leather briefcase with brass clasps
        [("#3f3f3f", 'path d="M28 24v-6c0-2 2-3 4-3h8c2 0 4 1 4 3v6h-3v-5H31v5z"'),
         ("#6a462f", 'rect x="8" y="24" width="56" height="36" rx="4"'),
         ("#f1b31c", 'rect x="20" y="34" width="6" height="5"'),
         ("#f1b31c", 'rect x="46" y="34" width="6" height="5"')],
        'path d="M8 36h12M26 36h20M52 36h12"'),
    "gold coin": _art(  # a gold coin with a star on it
        [("#f1b31c", 'circle cx="36" cy="36" r="24"'), ("#fcea2b", 'circle cx="36" cy="36" r="19"'),
         ("#f1b31c", 'path d="M36 24l3.5 7 7.5 1-5.5 5 1.5 7.5-7-3.5-7 3.5 1.5-7.5-5.5-5 7.5-1z"')]),
    "log pile": _art(  # three logs stacked, seen from their cut ends
        [("#6a462f", 'circle cx="22" cy="50" r="11"'), ("#f4aa41", 'circle cx="22" cy="50" r="8.5"'),
         ("#6a462f", 'circle cx="48" cy="50" r="11"'), ("#f4aa41", 'circle cx="48" cy="50" r="8.5"'),
         ("#6a462f", 'circle cx="35" cy="30" r="11"'), ("#f4aa41", 'circle cx="35" cy="30" r="8.5"')],
        'circle cx="22" cy="50" r="4.5"|circle cx="48" cy="50" r="4.5"|circle cx="35" cy="30" r="4.5"|'
        'path d="M22 50h0M48 50h0M35 30h0"'),
    "striped balloon": _art(  # a hot air balloon: a striped envelope over a basket on ropes
        [("#d22f27", 'path d="M36 4c14 0 22 10 22 22 0 10-10 18-16 24H30c-6-6-16-14-16-24 0-12 8-22 22-22z"'),
         ("#fcea2b", 'path d="M36 4c-5 6-7 18-6 46h12c1-28-1-40-6-46z"'),
         ("#a57939", 'rect x="30" y="58" width="12" height="8"')],
        'path d="M30 50l1 8M42 50l-1 8"|path d="M30 61h12"'),
    "upright tablet": _art(  # a tablet computer standing upright
        [("#3f3f3f", 'rect x="14" y="6" width="44" height="60" rx="4"'),
         ("#92d3f5", 'rect x="18" y="11" width="36" height="48"')],
        'circle cx="36" cy="62.5" r="1.5"'),
    "retro radio": _art(  # an old radio: a round speaker, a dial, two knobs and an aerial
        [("#a57939", 'rect x="8" y="22" width="56" height="38" rx="6"'), ("#d0cfce", 'circle cx="26" cy="41" r="11"'),
         ("#fcea2b", 'rect x="42" y="30" width="16" height="8"'), ("#3f3f3f", 'circle cx="46" cy="50" r="3"'),
         ("#3f3f3f", 'circle cx="56" cy="50" r="3"')],
        'path d="M19 37h14M17 41h18M19 45h14"|path d="M46 30v8M50 34h0"|path d="M52 22l10-16"|path d="M20 22v-4h32v4"'),
    "front-loading washer": _art(  # a washing machine: a round glass door with clothes inside, the control panel
        [("#ffffff", 'rect x="12" y="6" width="48" height="60" rx="3"'),
         ("#d0cfce", 'rect x="18" y="10" width="14" height="5"'),
         ("#9b9b9a", 'circle cx="36" cy="42" r="16"'), ("#92d3f5", 'circle cx="36" cy="42" r="12"'),
         ("#ea5a47", 'path d="M26 46c4-4 10 0 14-2s6 2 6 4c-4 5-16 5-20-2z"')],
        'path d="M12 18h48"|circle cx="50" cy="12" r="3"'),
    "office printer": _art(  # a printer: a sheet going in at the back, a printed sheet coming out at the front
        [("#ffffff", 'path d="M22 22V8h28v14z"'), ("#9b9b9a", 'path d="M16 22h40v8H16z"'),
         ("#d0cfce", 'path d="M10 30h52v22H10z"'),
         ("#ffffff", 'path d="M20 52h32l-2 12H22z"'), ("#5c9e31", 'circle cx="54" cy="38" r="2"')],
        'path d="M16 46h40"|path d="M27 56h18M26 60h14"'),
    "toilet roll": _art(  # a roll of toilet paper, its loose end hanging
        [("#ffffff", 'path d="M14 24v30c0 5 8 8 18 8s18-3 18-8V24z"'),
         ("#ffffff", 'ellipse cx="32" cy="24" rx="18" ry="7"'),
         ("#d0cfce", 'ellipse cx="32" cy="24" rx="6" ry="2.5"'),
         ("#ffffff", 'path d="M50 30v26c3 0 6 1 8 3V33c-2-2-5-3-8-3z"')]),
    "extinguisher with hose": _art(  # a red fire extinguisher: valve and handle on top, a hose and nozzle
        [("#d22f27", 'path d="M26 22c0-4 4-6 10-6s10 2 10 6v38c0 2-2 4-4 4H30c-2 0-4-2-4-4z"'),
         ("#ffffff", 'rect x="29" y="34" width="14" height="12"'), ("#3f3f3f", 'path d="M32 10h8v6h-8z"'),
         ("#3f3f3f", 'path d="M40 10l10-4v3l-10 4z"'), ("#3f3f3f", 'rect x="18" y="36" width="4" height="6"')],
        'path d="M32 12c-8 0-12 6-12 14v10"|path d="M32 38h8M32 42h6"'),
    "pineapple": _art(  # a pineapple: a criss-crossed yellow body under a crown of leaves
        [("#5c9e31", 'path d="M36 26c-2-8-1-16 0-22 2 6 3 14 0 22z"'),
         ("#5c9e31", 'path d="M34 26c-6-4-10-10-10-16 5 3 9 8 10 16z"'),
         ("#5c9e31", 'path d="M38 26c6-4 10-10 10-16-5 3-9 8-10 16z"'),
         ("#f1b31c", 'ellipse cx="36" cy="44" rx="14" ry="19"')],
        'path d="M27 31l18 22M24 41l14 17M33 27l15 18M45 31L27 53M48 41L34 58M39 27L24 45"'),
    "pancake stack": _art(  # a stack of pancakes with butter and syrup
        [("#ffffff", 'ellipse cx="36" cy="56" rx="28" ry="6"'),
         ("#f4aa41", 'path d="M12 28v22c0 3 11 5 24 5s24-2 24-5V28z"'),
         ("#f1b31c", 'ellipse cx="36" cy="28" rx="24" ry="5"'),
         ("#a57939", 'path d="M28 30c0 6 2 8 3 8s1-4 1-8z"'), ("#fcea2b", 'path d="M32 23h8l2 4H30z"')],
        'path d="M12 35.5c0 3 11 5 24 5s24-2 24-5M12 43c0 3 11 5 24 5s24-2 24-5"'),
    "carton of fries": _art(  # french fries standing in a red carton
        [("#fcea2b", 'path d="M22 12h4v22h-4zM27 8h4v26h-4zM32 11h4v23h-4zM37 6h4v28h-4zM42 10h4v24h-4zM47 '
                     '14h4v20h-4z"'),
         ("#d22f27", 'path d="M18 30c6 4 30 4 36 0l-4 34H22z"')],
        'path d="M32 44c0 3 4 3 4 0"'),
    "bee": _art(  # a bee flying, head on the left: a striped body and two wings
        [("#fcea2b", 'ellipse cx="38" cy="40" rx="16" ry="11"'),
         ("#3f3f3f", 'path d="M33 30c-2 7-2 14 0 21h5c-2-7-2-14 0-21z"'),
         ("#3f3f3f", 'path d="M43 30c-2 7-2 14 0 21h5c-2-7-2-14 0'
                                                                                '-21z"'),
         ("#3f3f3f", 'circle cx="21" cy="38" r="7"'), ("#3f3f3f", 'path d="M54 39l5 1-5 2z"'),
         ("#92d3f5", 'ellipse cx="32" cy="22" rx="6" ry="10" transform="rotate(-20 32 22)"'),
         ("#92d3f5", 'ellipse cx="44" cy="22" rx="6" ry="10" transform="rotate(20 44 22)"')],
        'path d="M18 32c-2-4-4-6-7-6M22 31c0-4-1-7-3-9"'),
    "acoustic guitar": _art(  # an acoustic guitar at a slant: the body, its sound hole, the neck
        [("#f4aa41", 'path d="M36 20c6 0 10 4 10 10 0 3-1 5-2 6 6 2 10 8 10 14 0 9-8 16-18 16s-18-7-18-16c0-6 4-12 '
                     '10-14-1-1-2-3-2-6 '
                     '0-6 4-10 10-10z"'),
         ("#3f3f3f", 'circle cx="36" cy="44" r="4.5"'), ("#6a462f", 'rect x="33.5" y="6" width="5" height="32"'),
         ("#6a462f", 'rect x="32" y="0" width="8" height="7" rx="1"'),
         ("#6a462f", 'rect x="30" y="54" width="12" height="3"')],
        'path d="M35 4v51M37 4v51"', transform="rotate(30 36 36)"),
    "donkey": _art(  # a grey donkey standing, head on the left: long ears, a pale muzzle, a tufted tail
        [("#9b9b9a", 'path d="M61 30c3 3 4 10 3 16l-2-1c0-5 0-10-1-13z"'), ("#3f3f3f", 'path d="M62 45l3 1-1 5-3-1z"'),
         ("#9b9b9a", 'path d="M25 43h4l-1 17h-3zM31 43h4v17h-3zM46 43h4v17h-3zM52 43h4l-1 17h-3z"'),
         ("#9b9b9a", 'path d="M7 24c-2 0-2-2-1-4 3-5 7-9 11-11l1-5 3 5c3 0 5 2 6 4l10 14c4-2 10-3 16-3 6 0 9 4 9 10 '
                     '0 6-4 '
                     '10-10 10H30c-5 0-8-4-8-9l-4-8-5-2z"'),
         ("#9b9b9a", 'path d="M19 9l-3-8 3 1 3 7z"'), ("#3f3f3f", 'path d="M21 9l3 0 12 18-2 1z"'),
         ("#d0cfce", 'ellipse cx="8.5" cy="22" rx="3.5" ry="2.5"'),
         ("#3f3f3f", 'path d="M25 60h4v3h-4zM31 60h4v3h-4zM46 60h4v3h-4zM52 60h4v3h-4z"')],
        'path d="M13 14h0"'),
    "shark": _art(  # a shark swimming to the left: dorsal fin, tail, a pale belly
        [("#9b9b9a", 'path d="M4 38c8-8 24-12 40-10l6-12 4 13c6 1 10 4 14 6l4-8v20l-4-6c-8 6-24 8-40 6l2 '
                     '6-8-6c-8-1-14-4-18'
                     '-9z"'),
         ("#ffffff", 'path d="M8 40c10 4 24 6 36 4-12 6-28 6-36-4z"')],
        'path d="M14 35h0"|path d="M22 34v6M25.5 33v7"'),
    "shopping trolley": _art(  # a supermarket trolley: wire basket, push handle on the left, four wheels
        [("#d0cfce", 'path d="M12 20h48l-6 24H20z"'), ("#3f3f3f", 'circle cx="22" cy="58" r="4"'),
         ("#3f3f3f", 'circle cx="48" cy="58" r="4"')],
        'path d="M12 20L8 10H2"|path d="M20 44l-2 8h36"|path d="M24 20l2 24M36 20v24M48 20l-2 24M14 28h44M16 36h40"'),
    "blue wheelbarrow": _art(  # a wheelbarrow: a blue tray, the wheel in front on the right, handles on the left
        [("#61b2e4", 'path d="M16 30h44l-8 16H24z"'), ("#3f3f3f", 'circle cx="52" cy="54" r="8"'),
         ("#9b9b9a", 'circle cx="52" cy="54" r="3"')],
        'path d="M18 34L4 28"|path d="M26 46v12h4"|path d="M44 46l8 8"'),
    "blue feather": _art(  # a feather: its vane on a long quill
        [("#61b2e4", 'path d="M52 8c-16 2-30 16-34 36 6 2 14 0 20-6 8-8 14-20 14-30z"')],
        'path d="M52 8L12 62"|path d="M44 18l4 4M38 24l6 5M32 31l6 5M26 38l5 4M40 16l-6-1M34 22l-8-1M28 29l-7 0"'),
    "ribbon bow": _art(  # a red ribbon tied in a bow, its two ends hanging
        [("#ea5a47", 'path d="M33 36l-8 24 6-3 5 4 1-25zM39 36l8 24-6-3-5 4-1-25z"'),
         ("#ea5a47", 'path d="M36 34c-10-12-26-12-26-2s16 8 26 2z"'),
         ("#ea5a47", 'path d="M36 34c10-12 26-12 26-2s-16 8-26 2z"'),
         ("#d22f27", 'circle cx="36" cy="34" r="5"')]),
}

# --- seated people (issue 12): one side-view pose, facing left like the mounts, that reads right both on a
# chair or bench and astride a horse or a bicycle: thighs forward, lower legs hanging, hands forward at the
# height of reins or a handlebar. Proportions of a seated adult: seat to crown about 0.52 of the stature, seat
# to sole about 0.25. The adults are drawn at the scale of OpenMoji's standing person (stature = its box
# height), so that they are recognisably the same figures; their seat point is SEATED_HIP.
SKIN = "#fcea2b"  # OpenMoji's default skin


def _num(v: float) -> str:
    return f"{v:.2f}".rstrip("0").rstrip(".")


def _limb(points: list[tuple[float, float]], width: float) -> str:
    """The outline of a limb along a polyline, ``width`` thick with round ends (an element without paint).

    Joins are mitred (the bends drawn here are gentle), so the outline is one closed path the pen draws round.
    """
    r = width / 2
    dirs = []
    for (x0, y0), (x1, y1) in zip(points, points[1:], strict=False):
        n = ((x1 - x0) ** 2 + (y1 - y0) ** 2) ** 0.5
        dirs.append(((x1 - x0) / n, (y1 - y0) / n))
    normals = [(-dy, dx) for dx, dy in dirs]

    def offset(side: float) -> list[tuple[float, float]]:
        out = []
        for i, (x, y) in enumerate(points):
            if i == 0 or i == len(points) - 1:
                nx, ny = normals[min(i, len(normals) - 1)]
                out.append((x + side * r * nx, y + side * r * ny))
            else:  # the two offset lines meet at the vertex plus r times the mean normal over cos(half angle)
                (ax, ay), (bx, by) = normals[i - 1], normals[i]
                k = side * r / (1 + ax * bx + ay * by)
                out.append((x + k * (ax + bx), y + k * (ay + by)))
        return out

    left, right = offset(1.0), offset(-1.0)[::-1]
    pts = " ".join(f"L{_num(x)} {_num(y)}" for x, y in left[1:])
    back = " ".join(f"L{_num(x)} {_num(y)}" for x, y in right[1:])
    arc = f"A{_num(r)} {_num(r)} 0 0 0"
    return (f'path d="M{_num(left[0][0])} {_num(left[0][1])} {pts} {arc} {_num(right[0][0])} {_num(right[0][1])} '
            f'{back} {arc} {_num(left[0][0])} {_num(left[0][1])}z"')


def _seated_adult(woman: bool) -> tuple[str, str]:
    """OpenMoji's standing person (or woman), seated in profile facing left, hip at SEATED_HIP."""
    # The torso, the near thigh and the hanging lower leg are one outline; the woman's front curves in at the
    # waist, as the inner lines of OpenMoji's standing woman do.
    front = "V37c.9-1.6.9-3.4 0-5-.5-1-.6-2.2-.3-3.3A4 4 0 0 1 39 24" if woman else "V28a4 4 0 0 1 4-4"
    body = ('path d="M41 24a4 4 0 0 1 4 4V39a4 4 0 0 1-4 4H30V57.5h-5.5a1.5 1.5 0 0 1 0-3H25V40a3 3 0 0 1 3-3H35'
            f'{front}z"')
    arm = _limb([(40.5, 27.5), (39.5, 35.5), (29.5, 34.5)], 3.8)
    details = ""
    if woman:  # OpenMoji's woman's ponytail at the back of the head; the hem of her skirt above the knee
        details = "path d=\"M42.2 14.1s.6-.3.9 0c.4.3.7 1.6 1.2 2.1a3.3 3.3 0 0 0 1.8 1.1\"|path d=\"M30.5 37.3v5.7\""
    return _art([(SKIN, body), (SKIN, 'circle cx="38.5" cy="17" r="2.97"'), (SKIN, arm)], details)


def _seated_child(girl: bool) -> tuple[str, str]:
    """The Abstract Scenes boy (or girl) in sketchbot's line style, seated in profile facing left, hip at CHILD_HIP.

    A child's head is a bigger share of its height; the colours are the clipart's, so the seated child reads
    as the standing one (dark hair, blue shirt and mint shorts; blond pigtails and a pink dress).
    """
    skin, hair, shirt, shoe = (("#e2b49b", "#edd524", "#fd79aa", "#3f3f3f") if girl
                               else ("#b58270", "#1f0f00", "#4e96d6", "#4e96d6"))
    legs = 'path d="M28 44V58.5h4V44z"'  # the lower leg, hanging from the knee
    foot = 'path d="M32.5 57.5V61H24.5a2 2 0 0 1 0-3.5z"'
    # the shirt or dress over the torso; the shorts or the skirt over the hips and thigh to above the knee
    torso = 'path d="M39 30.5h3a4 4 0 0 1 4 4V40H35V34.5a4 4 0 0 1 4-4z"'
    lap = ('path d="M46 40V43a3 3 0 0 1-3 3H28a3 3 0 0 1 0-6z"' if girl
           else 'path d="M46 40V43a3 3 0 0 1-3 3H32.5V40z"')
    thigh = 'path d="M34 40H28a3 3 0 0 0 0 6H34z"'
    head = 'circle cx="39" cy="23" r="6"'
    # the hair caps the top and the back of the head (the face looks left)
    hair_path = ('path d="M33.1 22A6 6 0 0 1 45 23.4V27.6C43.2 27.2 42 25.2 42.2 23 39.6 21.8 36.2 21.6 33.1 22z"')
    parts = [(skin, legs), (shoe, foot), (skin, thigh), (shirt, torso), ("#96d6d4" if not girl else shirt, lap),
             (skin, head), (hair, hair_path)]
    if girl:  # a pigtail at the back of the head
        parts.append((hair, 'path d="M45 21c3 0 4.5 2 4 5-.3 1.6-1.6 2.6-3 2.4l-1.6-1.8c.8-1.8.8-3.6.6-5.6z"'))
    parts.append((skin, _limb([(41, 33), (40, 38.5), (30.5, 37.5)], 3.6)))
    return _art(parts, 'path d="M34.8 22.4h0"')  # the eye


SKETCHBOT_SVGS.update({
    "seated person": _seated_adult(woman=False),  # OpenMoji's person and man are one drawing, as here
    "seated man": _seated_adult(woman=False),
    "seated woman": _seated_adult(woman=True),
    "seated boy": _seated_child(girl=False),
    "seated girl": _seated_child(girl=True),
})


# --- lying people (issue 12, "a man lying on a bed"): the same figures on their backs in profile, head on the
# left (the pillow end of the library's beds) and face up, the body straight along the surface and the feet
# turned up; drawn at the scale of the seated ones, so that the length from crown to heel is the figure's
# stature. Their rest point (LYING: ``hip``) is the underside of the body at the hip, to be put on a seat's or a
# bed's line (SEAT).


def _head_turned_up(cx: float, cy: float, sx: float, sy: float) -> str:
    """A transform that lays a head drawn upright and looking left at (sx, sy) on its back at (cx, cy): the
    crown to the left, the face up (mirrored to look right, then turned a quarter anticlockwise)."""
    return f'transform="translate({_num(cx)} {_num(cy)}) rotate(-90) scale(-1 1) translate({_num(-sx)} {_num(-sy)})"'


def _lying_adult(woman: bool) -> tuple[str, str]:
    """OpenMoji's standing person (or woman) lying on the back in profile, head on the left, hip at LYING_HIP."""
    # The torso and the legs are one outline along the back, the feet turned up at the right; the woman's
    # front dips at the waist, as the inner lines of OpenMoji's standing woman do.
    front = ("H20c1.8.5 3.6.5 5.4 0 1.8-.5 3.6-.7 5.4-.2 1.8.5 3.8 1 6.2.7" if woman else "H37")
    body = (f'path d="M18 34{front}L41 36.5H60.5V32a1.5 1.5 0 0 1 3 0V40a2 2 0 0 1-2 2H18a4 4 0 0 1 '
            '0-8z"')
    arm = _limb([(19.5, 37.4), (27, 38.4), (34, 37.6)], 3.8)
    details = "path d=\"M41 36.9v4.7\""  # the hip: where the legs part from the torso
    if woman:  # OpenMoji's woman's ponytail at the back of the head, under it on the pillow; her skirt's hem
        details = ("path d=\"M9.2 39.9s-.3.6 0 .9c.3.4 1.6.7 2.1 1.2a3.3 3.3 0 0 1 1.1 1.8\"|"
                   "path d=\"M46.5 36.9v4.7\"")
    return _art([(SKIN, body), (SKIN, 'circle cx="11" cy="37.2" r="2.97"'), (SKIN, arm)], details)


def _lying_child(girl: bool) -> tuple[str, str]:
    """The Abstract Scenes boy (or girl) of the seated pictures lying on the back, head on the left, hip at
    CHILD_LYING_HIP; the clipart's colours."""
    skin, hair, shirt, shoe = (("#e2b49b", "#edd524", "#fd79aa", "#3f3f3f") if girl
                               else ("#b58270", "#1f0f00", "#4e96d6", "#4e96d6"))
    legs = 'path d="M44 40H56V44.5H44z"'  # the lower legs along the surface
    foot = 'path d="M55 44.5H59.5V37a2.25 2.25 0 0 0-4.5 0z"'  # turned up
    torso = 'path d="M21 34.5H33V44.5H21a4 4 0 0 1-4-4V38.5a4 4 0 0 1 4-4z"'
    lap = ('path d="M33 34.5H41a3 3 0 0 1 3 3V44.5H33z"' if girl else 'path d="M33 34.5H40a3 3 0 0 1 3 3V44.5H33z"')
    thigh = 'path d="M40 39.5H46V44.5H40z"'
    turn = _head_turned_up(13.0, 38.0, 39.0, 23.0)
    head = 'circle cx="13" cy="38" r="6"'
    hair_path = (f'path {turn} d="M33.1 22A6 6 0 0 1 45 23.4V27.6C43.2 27.2 42 25.2 42.2 23 39.6 21.8 36.2 21.6 '
                 '33.1 22z"')
    parts = [(skin, legs), (shoe, foot), (skin, thigh), ("#96d6d4" if not girl else shirt, lap), (shirt, torso),
             (skin, head), (hair, hair_path)]
    if girl:  # the pigtail at the back of the head, on the pillow
        parts.append((hair, f'path {turn} d="M45 21c3 0 4.5 2 4 5-.3 1.6-1.6 2.6-3 2.4l-1.6-1.8c.8-1.8.8-3.6.6-5.6z"'))
    parts.append((skin, _limb([(21.5, 39.2), (28, 40), (34, 39.2)], 3.4)))
    return _art(parts, f'path {turn} d="M34.8 22.4h0"')  # the eye


SKETCHBOT_SVGS.update({
    "lying person": _lying_adult(woman=False),
    "lying man": _lying_adult(woman=False),
    "lying woman": _lying_adult(woman=True),
    "lying boy": _lying_child(girl=False),
    "lying girl": _lying_child(girl=True),
})

# --- second pictures of animals outside COCO that had one (issue 12: "replace the X" needs another picture to
# switch to): another pose, kind or view of each, in profile with the head on the left like OpenMoji's animals
# (FACING), but the crab, the monkey and the octopus, which face the viewer or have no front.


def _bezier(*points: tuple[float, float], n: int = 8) -> list[tuple[float, float]]:
    """Points along a chain of cubic Bezier segments (p0, c1, c2, p1, c1, c2, p2, ...), n per segment: the
    polyline of a smoothly curving limb (a swan's neck, an octopus's arm) for _limb."""
    out = [points[0]]
    for i in range(0, len(points) - 1, 3):
        p0, c1, c2, p1 = points[i:i + 4]
        for k in range(1, n + 1):
            t = k / n
            out.append((round((1 - t) ** 3 * p0[0] + 3 * (1 - t) ** 2 * t * c1[0] + 3 * (1 - t) * t * t * c2[0]
                              + t ** 3 * p1[0], 2),
                        round((1 - t) ** 3 * p0[1] + 3 * (1 - t) ** 2 * t * c1[1] + 3 * (1 - t) * t * t * c2[1]
                              + t ** 3 * p1[1], 2)))
    return out


def _spiral(cx: float, cy: float, r0: float, r1: float, turns: float, n: int = 31) -> str:
    """A spiral line (an element without paint) from radius r0 at its centre out to r1, ``turns`` times round,
    as n points of a polyline: the whorl of a shell."""
    pts = []
    for k in range(n):
        a = math.pi + k / (n - 1) * turns * 2 * math.pi
        r = r0 + (r1 - r0) * k / (n - 1)
        pts.append(f"{_num(cx + r * math.cos(a))} {_num(cy + r * math.sin(a))}")
    return 'path d="M' + "L".join(pts) + '"'


SKETCHBOT_SVGS.update({
    "blue crab": _art(  # a blue crab seen from above: a wide carapace pointed at the sides, red-tipped claws
        [("#61b2e4", _limb([(22, 40), (14, 46), (10, 54)], 3)), ("#61b2e4", _limb([(28, 43), (22, 50), (20, 58)], 3)),
         ("#61b2e4", _limb([(50, 40), (58, 46), (62, 54)], 3)), ("#61b2e4", _limb([(44, 43), (50, 50), (52, 58)], 3)),
         ("#61b2e4", _limb([(22, 32), (16, 26), (15, 20)], 4)), ("#61b2e4", _limb([(50, 32), (56, 26), (57, 20)], 4)),
         ("#61b2e4", 'path d="M4 36L18 30C26 25 46 25 54 30L68 36L54 41C46 47 26 47 18 41z"'),
         ("#d22f27", 'path d="M14 22C8 21 6 15 8 10C9 7 12 6 14 7L13 12L17 10C19 14 18 20 14 22z"'),
         ("#d22f27", 'path d="M58 22C64 21 66 15 64 10C63 7 60 6 58 7L59 12L55 10C53 14 54 20 58 22z"')],
        'path d="M31 28.5V25M41 28.5V25"|path d="M31 24h0M41 24h0"|path d="M30 36c4 2 8 2 12 0"'),
    "swimming dolphin": _art(  # a blue dolphin swimming level, beak on the left, a curved fin, a white belly
        [("#61b2e4", 'path d="M26 42C26 47 24 50 20 53C25 53 30 49 32 43z"'),
         ("#61b2e4", 'path d="M2 38C2 36 6 35.5 10 35.5C11 30 19 27 29 27H35C38 22 42 18 49 16C45 20 44 25 46 '
                     '29C52 30 57 '
                     '33 60 35L65 29C67 28 69 29 68 31L65 38L68 45C69 47 67 48 65 47L60 41C50 45 38 46 27 45C19 '
                     '44 13 41 '
                     '11 40C7 40 2 40 2 38z"'),
         ("#ffffff", 'path d="M11 40C17 42 26 44 36 44C28 46 18 45 11 40z"')],
        'path d="M15 34h0"|path d="M3 38.5H10"'),
    "feeding flamingo": _art(  # a flamingo on both legs, its neck arched down to feed, head at the ground on the left
        [("#ea5a47", _limb([(41, 32), (40, 46), (41, 61)], 1.8)),
         ("#ea5a47", _limb([(48, 32), (50, 46), (48, 61)], 1.8)),
         ("#ffa7c0", _limb(_bezier((34, 25), (31, 12), (21, 4), (15, 13), (10, 21), (12, 38), (14, 50)), 3.4)),
         ("#ffa7c0", 'path d="M32 26C32 18 42 16 52 18C60 19 66 22 68 26C64 28 62 32 56 34C48 37 36 35 32 26z"'),
         ("#3f3f3f", 'path d="M62 23.5C65 24 67 25 68 26C66 28 64 29 62 30C63 28 63 26 62 23.5z"'),
         ("#ffa7c0", 'circle cx="14.5" cy="53" r="3.2"'),
         ("#3f3f3f", 'path d="M12 55C10 57 10 60 12 61C13 59 15 57.5 17 56z"'),
         ("#ea5a47", 'path d="M38 61H43V63H38zM46 61H51V63H46z"')],
        'path d="M15.5 52h0"|path d="M44 24C50 26 56 26 60 25"'),
    "canada goose": _art(  # a Canada goose standing, head on the left: brown body, black neck, a white chin strap
        [("#3f3f3f", _limb([(37, 48), (37, 60)], 2.5)), ("#3f3f3f", _limb([(44, 48), (45, 60)], 2.5)),
         ("#3f3f3f", 'path d="M33 61H39V63H33zM41 61H47V63H41z"'),
         ("#a57939", 'path d="M20 38C22 30 34 26 46 27C56 28 64 30 68 34L62 37C62 45 54 51 42 51C30 51 20 47 20 38z"'),
         ("#3f3f3f", 'path d="M62 37L68 34L68 38C66 40 63 40 62 37z"'),
         ("#d0cfce", 'path d="M24 44C30 49 40 51 48 50C40 53 28 52 24 44z"'),
         ("#3f3f3f", _limb([(25, 35), (20, 24), (17, 14)], 6)),
         ("#3f3f3f", 'ellipse cx="14" cy="11" rx="6" ry="4.5"'), ("#3f3f3f", 'path d="M9 9L3 12L9 13z"'),
         ("#ffffff", 'path d="M13 11C15 10 18 11 19 13C18 16 15 16 13 14z"')],
        'path d="M34 36C42 34 52 35 58 38"'),
    "brown locust": _art(  # a brown locust in profile, head on the left: wings folded, a big hind leg up
        [("#a57939", _limb([(16, 42), (13, 50), (9, 58)], 2.2)),
         ("#a57939", _limb([(24, 43), (26, 51), (22, 58)], 2.2)),
         ("#f1b31c", 'path d="M12 32C16 28 22 30 24 34L56 36C62 37 66 39 66 41C62 44 56 44 50 44H22C16 46 10 42 10 38'
                     'C10 36 11 34 12 32z"'),
         ("#a57939", 'path d="M22 33C34 29 52 30 68 35C60 39 40 40 22 38z"'),
         ("#a57939", _limb([(56, 26), (53, 54), (61, 57)], 2.4)),
         ("#f1b31c", 'path d="M36 44C34 40 42 34 50 28C54 25 58 24 58 27C58 30 52 36 44 42C40 45 37 46 36 44z"')],
        'path d="M13 36h0"|path d="M12 32C10 22 14 14 24 10M14 31C14 22 20 16 30 14"|path d="M42 40l4-3M47 36l4-3"'),
    "yawning hippo": _art(  # a grey hippopotamus with its mouth wide open, head on the left: pink mouth, teeth
        [("#9b9b9a", 'path d="M28 48h8v13h-8zM54 48h8v13h-8z"'),
         ("#9b9b9a", 'path d="M30 30C36 20 56 20 63 27C68 32 68 44 64 50H28z"'),
         ("#9b9b9a", 'path d="M34 30C28 22 20 14 12 12C7 11 4 14 6 18C10 26 8 36 6 44C5 48 8 50 12 48C20 46 28 44 34 '
                     '42z"'),
         ("#ffa7c0", 'path d="M8 19C14 24 24 30 30 36C24 40 16 43 7 44C10 36 11 28 8 19z"'),
         ("#ffffff", 'path d="M11 21l3 2v4l-3-1zM9.5 40l3.5-.5v-4l-3.5 1z"'),
         ("#9b9b9a", 'circle cx="28" cy="21" r="2.5"')],
        'path d="M22 24h0"|path d="M10 14h0"|path d="M28 48v-6"'),
    "hopping kangaroo": _art(  # a grey kangaroo in mid-hop, head on the left: leaning forward, tail out behind
        [("#9b9b9a", 'path d="M52 36C58 38 64 40 70 44C70 46 68 47 66 46C62 45 56 44 52 44z"'),
         ("#9b9b9a", _limb([(46, 49), (54, 57), (67, 61)], 4)),
         ("#9b9b9a", 'path d="M16 20C20 18 28 20 36 24C46 28 56 32 57 42C58 50 52 54 46 53C40 52 36 48 32 44C28 '
                     '40 24 36 '
                     '21 31C19 27 17 24 16 20z"'),
         ("#9b9b9a", 'path d="M15 14L17 4C19 5 20 9 18 14z"'), ("#9b9b9a", 'path d="M12 14L11 5C14 6 15 10 15 14z"'),
         ("#9b9b9a", 'path d="M3 19C3 16 8 13 13 13C17 13 20 15 20 19C20 22 16 24 12 23C8 22.5 3 22 3 19z"'),
         ("#9b9b9a", _limb([(24, 33), (22, 38), (18, 40)], 2.5))],
        'path d="M13 17h0"|path d="M3.5 19h0"|path d="M38 42C42 37 48 36 52 39"'),
    "lying leopard": _art(  # a leopard lying down, head up on the left, paws forward, tail along the ground
        [("#f1b31c", _limb([(58, 53), (66, 55), (69, 50)], 3.5)),
         ("#f1b31c", 'path d="M20 44C22 36 34 33 46 34C56 35 62 40 62 47C62 53 58 56 52 56H24C19 56 18 50 20 44z"'),
         ("#f1b31c", _limb([(26, 53), (8, 55)], 5)),
         ("#f1b31c", 'circle cx="20" cy="32" r="8"'), ("#f1b31c", 'circle cx="16" cy="25" r="2.5"'),
         ("#f1b31c", 'circle cx="25" cy="25" r="2.5"'), ("#ffffff", 'ellipse cx="15" cy="36" rx="4" ry="3"')],
        'path d="M16 31h0M23 31h0"|path d="M14 35h2"|'
        'path d="M32 39h0M38 37h0M44 40h0M50 38h0M56 42h0M36 45h0M42 48h0M48 46h0M54 50h0M30 48h0"|'
        'circle cx="40" cy="42" r="1.2"|circle cx="52" cy="44" r="1.2"|circle cx="34" cy="42" r="1.2"|'
        'circle cx="46" cy="52" r="1.2"|path d="M20 41h0M24 44h0M65 54h0"'),
    "sitting monkey": _art(  # a brown monkey sitting, seen from the front: a pale face, big ears, a curled tail
        [("#a57939", _limb([(44, 58), (56, 56), (62, 48), (60, 40), (55, 39)], 3)),
         ("#a57939", 'ellipse cx="36" cy="46" rx="12" ry="13"'), ("#e2b49b", 'ellipse cx="36" cy="48" rx="7" ry="8"'),
         ("#a57939", 'ellipse cx="27" cy="58" rx="8" ry="5"'), ("#a57939", 'ellipse cx="45" cy="58" rx="8" ry="5"'),
         ("#a57939", _limb([(27, 38), (22, 48), (28, 55)], 5)), ("#a57939", _limb([(45, 38), (50, 48), (44, 55)], 5)),
         ("#a57939", 'circle cx="24" cy="21" r="5"'), ("#a57939", 'circle cx="48" cy="21" r="5"'),
         ("#e2b49b", 'circle cx="24" cy="21" r="2.5"'), ("#e2b49b", 'circle cx="48" cy="21" r="2.5"'),
         ("#a57939", 'circle cx="36" cy="21" r="12"'),
         ("#e2b49b", 'path d="M36 17C38 13 45 13 45 19C45 22 43 24 43 26C43 30 40 32 36 32C32 32 29 30 29 26C29 24 27 '
                     '22 27 19C27 13 34 13 36 17z"')],
        'path d="M32.5 19h0M39.5 19h0"|path d="M35 24h0M37 24h0"|path d="M33 28c2 1 4 1 6 0"'),
    "swimming octopus": _art(  # an orange octopus swimming, its head up on the right, arms streaming down-left
        [("#e27022", _limb(_bezier((36, 38), (26, 44), (18, 50), (10, 46), (6, 44), (4, 50), (8, 52)), 4)),
         ("#e27022", _limb(_bezier((40, 40), (36, 52), (26, 60), (16, 58), (12, 58), (10, 62), (14, 64)), 4)),
         ("#e27022", _limb(_bezier((44, 42), (46, 52), (38, 58), (42, 64), (44, 67), (48, 66), (48, 64)), 4)),
         ("#e27022", _limb(_bezier((48, 40), (56, 48), (60, 56), (66, 54), (69, 53), (69, 49), (66, 49)), 4)),
         ("#e27022", 'ellipse cx="46" cy="22" rx="14" ry="16" transform="rotate(30 46 22)"'),
         ("#e27022", 'path d="M32 34C34 42 46 46 52 38z"')],
        'path d="M38 30h0M44 33h0"|path d="M20 48h0M11 46h0M30 57h0M20 58.5h0M42 56h0M43 64h0M56 50h0M64 54h0"'),
    "peacock in profile": _art(  # a peacock in profile, head on the left: a crest, a blue neck, its long train down
        [("#5c9e31", 'path d="M34 38C50 32 64 40 70 58L68 64C56 62 42 56 34 50z"'),
         ("#1e50a0", 'ellipse cx="52" cy="47" rx="2.5" ry="2"'), ("#1e50a0", 'ellipse cx="60" cy="52" rx="2.5" ry="2"'),
         ("#1e50a0", 'ellipse cx="65" cy="59" rx="2.5" ry="2"'), ("#1e50a0", 'ellipse cx="45" cy="42" rx="2.5" ry="2"'),
         ("#1e50a0", 'ellipse cx="56" cy="58" rx="2.5" ry="2"'),
         ("#9b9b9a", _limb([(28, 48), (27, 62)], 2)), ("#9b9b9a", _limb([(33, 48), (34, 62)], 2)),
         ("#1e50a0", 'ellipse cx="30" cy="41" rx="10" ry="9"'),
         ("#1e50a0", _limb(_bezier((25, 36), (22, 30), (19, 24), (19, 17)), 5.5)),
         ("#1e50a0", 'circle cx="18.5" cy="15" r="4"'),
         ("#f1b31c", 'path d="M15 14L10 16L15 17z"')],
        'path d="M18 11l-2-6M20 11l1-6M19 11V5"|path d="M16 4h0M19 4h0M22 4h0"|path d="M17.5 14h0"|'
        'path d="M30 38C34 38 37 40 38 44"'),
    "white rhino": _art(  # a two-horned rhinoceros grazing, its head low on the left
        [("#9b9b9a", 'path d="M26 44h7v16h-7zM35 44h6v16h-6zM50 44h6v16h-6zM57 44h7v16h-7z"'),
         ("#9b9b9a", 'path d="M22 28C30 20 52 20 60 26C66 30 67 40 64 46H24C20 44 18 42 14 46C12 50 6 52 4 48C3 '
                     '44 6 38 '
                     '10 34C14 30 18 28 22 28z"'),
         ("#d0cfce", 'path d="M5 44L3 31L11 40z"'), ("#d0cfce", 'path d="M12 36L12 30L16 34z"'),
         ("#9b9b9a", 'path d="M24 26L23 21L28 24z"'),
         ("#3f3f3f", 'path d="M26 60h7v2h-7zM35 60h6v2h-6zM50 60h6v2h-6zM57 60h7v2h-7z"')],
        'path d="M18 36h0"|path d="M24 30c2 5 2 10 0 14"'),
    "sea lion": _art(  # a brown sea lion sitting up on its flippers, head raised on the left
        [("#6a462f", 'path d="M50 58L66 61L64 54z"'),
         ("#a57939", 'path d="M22 20C26 26 34 36 44 42C52 47 58 52 56 58C54 61 50 62 46 62H30C26 62 24 58 26 52C28 44 '
                     '26 32 18 22z"'),
         ("#a57939", 'path d="M12 14C14 9 22 8 26 12C28 16 26 22 22 24C18 24 14 20 8 18C6 17 7 15 12 14z"'),
         ("#6a462f", 'path d="M28 48C26 54 22 58 16 62H28C30 58 32 54 32 50z"')],
        'path d="M17 13h0"|path d="M8 17h0"|path d="M8 18l-3 1"'),
    "black swan": _art(  # a black swan swimming, head on the left: an S neck, a red beak, its wing feathers raised
        [("#3f3f3f", 'path d="M22 46C24 38 34 36 42 36C48 28 56 22 66 22C62 28 66 34 62 42C58 50 46 56 34 56C26 '
                     '56 22 52 '
                     '22 46z"'),
         ("#3f3f3f", _limb(_bezier((25.5, 43), (21, 36), (30, 28), (27, 18), (25, 12), (23, 10), (19, 11)), 4.5)),
         ("#3f3f3f", 'circle cx="18.5" cy="12" r="4"'), ("#d22f27", 'path d="M15 10.5L6 14.5L15 15z"'),
         ("#ffffff", 'path d="M9 13.2L10.5 12.5V14.7H9z"')],
        'path d="M44 38C48 36 52 32 56 30M46 42C52 40 56 36 60 34"'),
    "sitting tiger": _art(  # an orange tiger sitting in profile, head on the left: white chest, black stripes
        [("#e27022", _limb(_bezier((52, 60), (60, 61), (66, 59), (67, 50)), 4)),
         ("#e27022", 'path d="M24 30C28 26 36 28 42 34C50 40 58 46 58 54C58 60 54 62 48 62H30C26 62 24 58 24 54z"'),
         ("#e27022", 'path d="M20 36h6v24h-6zM28 38h6v22h-6z"'),
         ("#ffffff", 'path d="M20 60h6v2h-6zM28 60h6v2h-6z"'),
         ("#e27022", 'circle cx="23" cy="22" r="9"'), ("#e27022", 'circle cx="19" cy="14" r="3"'),
         ("#e27022", 'circle cx="28" cy="14" r="3"'), ("#ffffff", 'ellipse cx="16" cy="26" rx="5" ry="3.5"')],
        'path d="M19 21h0"|path d="M13 25h2"|path d="M24 14l1 4M30 20l-3 2M31 24l-3 1"|'
        'path d="M38 34l-2 5M44 38l-2 6M50 42l-3 6M55 48l-4 4M46 54l-4 5"|path d="M64 58.5l-1-3M66.5 53l-3 .5"|'
        'path d="M21 42h3M29 44h3M21 50h3M29 52h3"'),
    "sea turtle": _art(  # a sea turtle swimming in profile, head on the left: a low brown shell, long flippers
        [("#b1cc33", 'path d="M56 40C58 46 62 49 67 49C67 45 65 41 62 39z"'),
         ("#b1cc33", 'path d="M22 36C17 31 10 29 6 31C2 33 2 39 6 41C10 43 17 43 24 40z"'),
         ("#a57939", 'path d="M19 38C21 27 33 21 44 21C55 21 63 28 65 38z"'),
         ("#f1b31c", 'path d="M17 38H67C67 41 65 43 62 43H22C19 43 17 41 17 38z"'),
         ("#b1cc33", 'path d="M27 41C23 49 18 55 10 60C20 61 32 54 36 43z"')],
        'path d="M8 34h0"|path d="M3.5 37.5h4"|path d="M31 38C30 32 32 27 36 24M50 38C51 32 50 27 47 23M26 31H60"'),
    # third pictures
    "hermit crab": _art(  # a hermit crab in a spiral shell, its red head, claw and legs out on the left
        [("#d22f27", _limb([(22, 53), (18, 58), (15, 63)], 2.5)),
         ("#d22f27", _limb([(27, 54), (25, 59), (24, 63)], 2.5)),
         ("#d22f27", _limb([(32, 54), (32, 59), (32, 63)], 2.5)),
         ("#f1b31c", 'circle cx="44" cy="35" r="20"'),
         ("#d22f27", 'path d="M33 39C26 37 19 39 17 45C16 51 21 55 29 55L36 53z"'),
         ("#d22f27", 'ellipse cx="11" cy="49" rx="7" ry="5"')],
        'path d="M4.5 49H10"|path d="M22 39l-3-8M26 38l0-8"|path d="M19 30h0M26 29h0"|'
        + _spiral(44, 36, 1, 13, 2.6)),
    "resting goose": _art(  # a grey goose sitting on the ground, head on the left: an orange beak, folded wings
        [("#9b9b9a", 'path d="M14 48C14 38 26 34 40 35C50 35 58 31 66 26C65 36 64 44 58 50C52 56 40 58 28 58'
                     'C18 58 14 54 14 48z"'),
         ("#d0cfce", 'path d="M16 52C22 56 34 58 44 56C36 60 22 60 16 52z"'),
         ("#9b9b9a", _limb([(22, 40), (18, 28), (16, 17)], 6)),
         ("#9b9b9a", 'ellipse cx="14" cy="14" rx="6" ry="4.5"'), ("#e27022", 'path d="M9 12L2 15.5L9 17z"')],
        'path d="M13 12.5h0"|path d="M32 42C42 40 52 38 60 34M36 48C46 46 54 43 60 40"'),
})


# --- lying pets ("a cat sleeping on the bed", "a dog laying on the grass"): OpenMoji's cat and dog (their colours,
# head on the left as their standing pictures have it) lying on the belly in profile, the head up, the front paws
# stretched out along the surface and the tail laid along it behind; drawn at the scale of the standing pictures.
# Their rest point (LYING: ``hip``) is the underside of the body below the haunch, on the outline's outer edge.
SKETCHBOT_SVGS.update({
    "lying cat": _art(
        [("#f4aa41", 'path d="M52 49c6 1 11-1 13-5 1-2 3.5-1.5 3 .5-1 5-7 9.5-16 8.5z"'),  # the tail, laid behind
         ("#f4aa41", 'path d="M18 44c2-7 10-11 22-11 11 0 18 5 18 13 0 4-2 7-5 7H21c-2.5 0-4-2-4-4z"'),  # body
         ("#e27022", 'path d="M40 53c-1-7 3-12 9-12 5 0 8 4 8 8 0 2-1.5 4-4 4z"'),  # the haunch, folded under
         ("#f4aa41", 'path d="M7 49h17v4H9a2 2 0 0 1-2-2z"'),  # the front paws, stretched out
         ("#f4aa41", 'path d="M10 31l-.5-9 6.5 5z"'), ("#f4aa41", 'path d="M18 27l5-6.5 1.5 9z"'),  # the ears
         ("#f4aa41", 'circle cx="17" cy="34" r="8"')],
        'path d="M12.5 33h0"|path d="M9.2 36.5h0"|path d="M33 34v4M38.5 33v4.5M44 33.5v4"'),  # eye, nose, stripes
    "lying dog": _art(
        [("#f4aa41", 'path d="M57 50c5 0 9-1 11.5-3.5 1.5-1.5 3.5-.5 2.5 1.5-2 3.5-7 6-14 6z"'),  # the tail
         ("#e27022", 'path d="M43 54c-1.5-8 3-13 9.5-13 5.5 0 9 4.5 9 9 0 2.5-1.5 4-4 4z"'),  # the hind leg, folded
         ("#f4aa41", 'path d="M4 50h22v4H6a2 2 0 0 1-2-2z"'),  # the front legs, stretched out
         # the head: the skull and the muzzle in one outline; the nose
         ("#f4aa41", 'path d="M13.25 22.5A8.5 8.5 0 1 1 14.5 31.5H9.5C6.5 31.5 4 29.5 4 27s2-4.5 5-4.5z"'),
         ("#3f3f3f", 'circle cx="5.5" cy="25.5" r="1.8"')],
        # the eye, the mouth; the ear pricked up and the body with the neck raised, their edges where they show
        'path d="M15 24h0"|path d="M6.5 30.5c2 .8 5 .8 7-.5"|path d="M19.5 18L25 9l2.5 11.5"|'
        'path d="M17.5 33.5c-2.5 5-3 11-2.5 16.5 0 2 1.5 4 4 4H56c4 0 7-5 7-11 0-7-5-12-15-12H28"',
        fills=(("#f4aa41", 'path d="M15 50c-1-7 0-13 3-18l12-1h18c10 0 15 5 15 12 0 6-3 11-7 11H19c-2.5 0-4-2-4-4z"'),
               ("#f4aa41", 'path d="M19.5 18L25 9l2.5 11.5z"'))),
})


# Third pictures, round thirds5: animals that had two pictures (issue 12: "a second and third picture for every
# label that has one"), each another kind, pose or view of the animal, in profile with the head on the left like
# the label's others (FACING), drawn for sketchbot with the helpers above (_art, _limb, _bezier).
SKETCHBOT_SVGS.update({
    "pecking hen": _art(  # a brown hen pecking at the ground, head down on the left: red comb, a dark tail up
        [("#f1b31c", _limb([(38, 50), (38, 61), (34, 63)], 2.2)), ("#f1b31c", _limb([(38, 61), (42, 63)], 2.2)),
         ("#f1b31c", _limb([(46, 50), (47, 61), (43, 63)], 2.2)), ("#f1b31c", _limb([(47, 61), (51, 63)], 2.2)),
         ("#a57939", 'path d="M56 27C46 22 32 24 26 30C22 34 20 40 18 44C16 46 12 46 10 48C8 50 8 54 10 56C12 58 16 '
                     '58 18 56C20 52 22 50 26 48C30 52 40 54 48 52C56 50 62 45 62 39C62 33 60 29 56 27z"'),
         ("#d22f27", 'path d="M9 48C6 45 8 41 11 43C11 39 16 39 16 43C19 41 21 44 19 47z"'),
         ("#f1b31c", 'path d="M9.5 51L4 57L11 56z"'), ("#d22f27", 'ellipse cx="13" cy="59" rx="1.8" ry="2"')],
        'path d="M13.5 50.5h0"|path d="M30 38C36 46 46 48 54 42"|path d="M55 31C57 24 60 19 63 16M59 35C62 30 64 '
        '26 65 22"|path d="M51.5 26C53 21 57 15 64 12C66 17 67 23 65 28C67 31 66 35 62.5 37"',
        # the tail fans up behind the body: its edge is drawn where it shows
        fills=(("#6a462f", 'path d="M50 32C52 22 57 15 64 12C66 17 67 23 65 28C67 31 66 35 62 39z"'),)),
    "lying tiger": _art(  # a tiger lying down, head up on the left, paws out in front: a white muzzle, stripes
        [("#e27022", _limb(_bezier((58, 52), (64, 55), (68, 53), (69, 46)), 3.5)),
         ("#e27022", 'path d="M22 42C24 34 36 31 48 32C58 33 64 39 64 46C64 52 60 55 54 55H26C21 55 20 48 22 42z"'),
         ("#e27022", _limb([(30, 51), (9, 52)], 5.5)),
         ("#e27022", 'circle cx="20" cy="30" r="9.5"'), ("#e27022", 'circle cx="13.5" cy="22" r="3"'),
         ("#e27022", 'circle cx="26.5" cy="22" r="3"'), ("#ffffff", 'ellipse cx="17" cy="35" rx="6" ry="4"')],
        'path d="M16.5 29h0M23.5 29h0"|path d="M15 32.5h3"|path d="M20 21v3.5M15.5 23.5l1.5 2M24.5 23.5l-1.5 2"|'
        'path d="M34 32.5l-1 6M40 31.5l-1 7M46 32l-1 7M52 33l-2 6.5M58 35.5l-3 5.5M62 41l-4 3"|'
        'path d="M48 55C46 49 50 44 56 43M38 55l1-4.5M43 55l.5-4"|path d="M64.5 54.5l.5-3M67.5 50.5l-3-.5"|'
        'path d="M13 49.5v5M17 49.5v5"'),
    "resting flamingo": _art(  # a flamingo sitting on the ground, legs folded under it, its neck in an S
        [("#ea5a47", 'path d="M22 60C22 56 30 55 34 57L33 61H23z"'),
         ("#ffa7c0", 'path d="M26 52C28 44 38 40 50 42C58 43 66 46 69 50C64 52 64 56 58 59C50 62 34 62 28 60'
                     'C25 58 25 55 26 52z"'),
         ("#ffa7c0", _limb(_bezier((31, 47), (24, 36), (20, 30), (24, 24), (28, 18), (28, 10), (21, 9)), 3.6)),
         ("#ffa7c0", 'circle cx="20" cy="10" r="3.6"'),
         ("#ffffff", 'path d="M17 8.5C14 9 11 11 11 14C13 14 15 13 17.5 12.5z"'),
         ("#3f3f3f", 'path d="M11 14C11 16 12 18 13.5 19C14 17 14 15 14.2 13.3z"'),
         ("#ea5a47", 'path d="M46 46C54 45 62 47 68 50C62 52 58 55 52 56C48 55 44 52 46 46z"')],
        'path d="M20.5 9h0"|path d="M60 51l6 2M56 53l5 3"'),
    "trotting rhino": _art(  # a grey rhinoceros trotting, head up on the left, its long horn raised, legs spread
        [("#9b9b9a", _limb([(64, 30), (68, 26), (69, 22)], 2.2)),
         ("#9b9b9a", 'path d="M26 44h8l-5 16h-8zM36 44h7l-2 16h-7zM50 44h7l2 16h-7zM57 44h7l5 15h-8z"'),
         ("#3f3f3f", 'path d="M21 60h8l-.5 2.5h-8zM34 60h7v2.5h-7zM52 60h7l.5 2.5h-7zM61 59h8l1 2.5h-8z"'),
         ("#9b9b9a", 'path d="M24 22C32 16 54 16 62 22C68 27 69 38 65 48H28C23 48 20 45 18 42C14 40 8 38 4 35'
                     'C2 33 2 30 5 29C10 27 16 24 24 22z"'),
         ("#d0cfce", 'path d="M4.5 29.5L3 14L11 27z"'), ("#d0cfce", 'path d="M13 26L14.5 19L18 24.5z"'),
         ("#9b9b9a", 'path d="M24 22.5L24 14L30 20z"')],
        'path d="M19 30h0"|path d="M31 19c2 8 2 20 0 29M54 20c-2 8-2 20 0 28"|path d="M4 34h3"'),
    "peacock with fan": _art(  # a peacock in profile, head on the left, its train raised in a fan behind it
        [("#9b9b9a", _limb([(29, 50), (27, 62)], 2)), ("#9b9b9a", _limb([(35, 50), (36, 62)], 2)),
         ("#5c9e31", 'path d="M30 50C24 32 32 12 50 8C64 6 72 24 70 44C66 50 56 54 44 54z"'),
         *(part for x, y in ((42, 15), (53, 12), (62.5, 17.5), (67, 28), (67.5, 40), (35.5, 27), (33.5, 39))
           for part in (("#b1cc33", f'circle cx="{x}" cy="{y}" r="3.4"'), ("#1e50a0", f'circle cx="{x}" cy="{y}" '
                                                                                   'r="1.3"'))),
         ("#1e50a0", 'ellipse cx="31" cy="44" rx="9" ry="8"'),
         ("#1e50a0", _limb(_bezier((27, 39), (23, 33), (20, 27), (20, 20)), 5.5)),
         ("#1e50a0", 'circle cx="19.5" cy="18" r="4"'), ("#f1b31c", 'path d="M16 17L11 19L16 20z"')],
        'path d="M19 14l-2-6M21 14l1-6M20 14V8"|path d="M17 7h0M20 7h0M23 7h0"|path d="M18.5 17h0"|'
        'path d="M30 40C34 40 37 42 38 47"|'
        'path d="M40 48L39 31M43 48L47 20M46 49L56 22M49 50L62 30M52 51L64 42"'),
    "cockatoo": _art(  # a white cockatoo perched on a branch, head on the left: a yellow crest raised, a dark beak
        [("#a57939", _limb([(8, 58.5), (62, 57.5)], 4.5)),
         ("#ffffff", 'path d="M43 46L55 64C50 67 42 65 36 58z"'),
         ("#ffffff", 'path d="M27 21C35 18 44 22 46 30C48 40 46 50 41 56C37 59 29 58 26 52C24 46 24 38 24 32'
                     'C23 28 23 24 27 21z"'),
         ("#f1b31c", 'path d="M34 17C37 11 41 8 46 7C44 11 40 14 36 19z"'),
         ("#f1b31c", 'path d="M32 15C32 9 34 4 38 1C39 6 37 11 35 16z"'),
         ("#f1b31c", 'path d="M29.5 16C26 11 24 7 25 2C29 5 32 10 33 15z"'),
         ("#ffffff", 'circle cx="29" cy="22" r="8"'),
         ("#3f3f3f", 'path d="M22 19C17 19 15 24 17 29C19 27 21 26 23 26C24 24 24 21 22 19z"'),
         ("#3f3f3f", _limb([(32, 56), (31, 58)], 2.5)), ("#3f3f3f", _limb([(37, 56), (38, 58)], 2.5))],
        'path d="M27 20.5h0"|path d="M34 34C38 40 40 46 39 52"'),
    "lying goat": _art(  # a white goat lying down, head up on the left: horns curving back, a beard, brown patches
        [("#ffffff", 'path d="M60 40l4-5 2 2-4 4.5z"'),
         ("#ffffff", 'path d="M56 35C48 33 40 33 34 34L30 24C28 20 24 19 21 20L12 26C9 28 9 31 12 32L18 31C20 36 21 '
                     '40 22 44C20 50 21 55 26 56H52C58 56 62 53 62 47C62 41 60 37 56 35z"'),
         ("#a57939", 'ellipse cx="45" cy="44" rx="7" ry="5"'), ("#a57939", 'ellipse cx="56" cy="48" rx="3.5" ry="3"'),
         ("#ffffff", _limb([(31, 53), (17, 54)], 4.5)), ("#3f3f3f", 'path d="M13 52h3.5v4.5H13z"'),
         ("#9b9b9a", 'path d="M24 20c1-6 7-9 12-7-4 1-6 4-7 8z"'), ("#d0cfce", 'path d="M12 32l1 6 4-6.5z"')],
        'path d="M19 24.5h0"|path d="M27 24.5l6 1.5"|path d="M44 56c-1-5 2-8 6-8"'),
    "grasshopper from above": _art(  # a green grasshopper seen from above, head up: long feelers, big hind legs
        [("#5c9e31", _limb([(31, 25), (24, 20), (22, 15)], 3)), ("#5c9e31", _limb([(41, 25), (48, 20), (50, 15)], 3)),
         ("#5c9e31", _limb([(31, 32), (23, 35), (21, 40)], 3)), ("#5c9e31", _limb([(41, 32), (49, 35), (51, 40)], 3)),
         ("#5c9e31", _limb([(15, 52), (21, 67)], 3.2)), ("#5c9e31", _limb([(57, 52), (51, 67)], 3.2)),
         ("#b1cc33", _limb([(30, 36), (15, 52)], 8)), ("#b1cc33", _limb([(42, 36), (57, 52)], 8)),
         ("#5c9e31", 'path d="M28 33C28 29 44 29 44 33L43 58C42 67 30 67 29 58z"'),
         ("#b1cc33", 'path d="M28 22C28 19 44 19 44 22V33C44 36 28 36 28 33z"'),
         ("#b1cc33", 'ellipse cx="36" cy="15" rx="6.5" ry="6.5"')],
        'path d="M33 10C30 6 26 3 21 2M39 10C42 6 46 3 51 2"|path d="M33 14h0M39 14h0"|path d="M36 38V62"'),
    "braying donkey": _art(  # a brown donkey braying, head raised on the left, mouth open: long ears, dark mane
        [("#a57939", 'path d="M61 30c3 3 4 10 3 16l-2-1c0-5 0-10-1-13z"'), ("#3f3f3f", 'path d="M62 45l3 1-1 5-3-1z"'),
         ("#a57939", 'path d="M25 42h4l-1 18h-3zM31 42h4v18h-3zM46 42h4v18h-3zM52 42h4l-1 18h-3z"'),
         ("#a57939", 'path d="M25 11L31 2L33.5 3.5L28.5 13z"'),
         ("#a57939", 'path d="M36 27C40 25 46 24 53 24C59 24 62 28 62 34C62 40 58 44 52 44H30C25 44 22 40 22 35'
                     'L17 25L8 22C6 21 4 20 4 18L9.5 16.5L3.5 13C3 9 4 6 7 5C9 4 11 5 12 5L21 8C24 10 26 13 28 17z"'),
         ("#a57939", 'path d="M21 9L26 0.5L28.5 2L24.5 11z"'), ("#3f3f3f", 'path d="M26 14l3-1 9 13-2 1.5z"'),
         ("#d0cfce", 'path d="M3.5 13C3 9 4 6 7 5C9 4 11 5 12 5L10.5 11C8 12 5 12.5 3.5 13z"'),
         ("#3f3f3f", 'path d="M25 60h4v3h-4zM31 60h4v3h-4zM46 60h4v3h-4zM52 60h4v3h-4z"')],
        'path d="M17 11.5h0"|path d="M6 8h0"'),
    "kneeling camel": _art(  # a camel kneeling, its legs folded under it, head up on the left: one hump
        [("#e27022", _limb([(65, 40), (67, 47), (66, 53)], 2.2)),
         ("#f4aa41", 'path d="M28 58C24 58 22 56 22 50C22 46 24 43 27 41C20 42 15 39 14 33L13.5 27.5C10 27.5 6 27.5'
                     ' 4 26C2 25 2 23 2 22C2 17 7 15.5 12 15.5C16 15.5 18.5 18.5 18.5 22L19.5 30C20 34 24 36 30 35'
                     'C33 34 35 33 37 33C40 26 42 21 46 21H50C54 21 56 25 58 31C63 34 67 42 66 50C66 56 62 58 56 58z"'),
         ("#f4aa41", 'path d="M14.5 16L16 11L18.5 15.5z"'),
         ("#f4aa41", _limb([(32, 56), (14, 57.5)], 5)), ("#e27022", 'ellipse cx="56" cy="55" rx="6" ry="3.5"')],
        'path d="M11.5 20h0"|path d="M3 24h3"|path d="M40 45C46 41 54 41 60 46"'),
    "pig from the front": _art(  # a pink pig seen from the front: a round snout, floppy ears, four short legs
        [("#ffa7c0", 'path d="M21 54h7v8h-7zM44 54h7v8h-7z"'),
         ("#e87f9e", 'path d="M21 62h7v2h-7zM44 62h7v2h-7z"'),
         ("#ffa7c0", 'ellipse cx="36" cy="42" rx="19" ry="15"'),
         ("#ffa7c0", 'path d="M27 56h7v7h-7zM38 56h7v7h-7z"'),
         ("#e87f9e", 'path d="M27 62h7v2h-7zM38 62h7v2h-7z"'),
         ("#ffa7c0", 'circle cx="36" cy="30" r="13"'),
         ("#ffa7c0", 'path d="M25 22L17 15L19 29z"'), ("#ffa7c0", 'path d="M47 22L55 15L53 29z"'),
         ("#e87f9e", 'ellipse cx="36" cy="35" rx="6.5" ry="4.5"')],
        'path d="M31 27h0M41 27h0"|path d="M33.5 35h0M38.5 35h0"|path d="M32 42c2.5 1.5 5.5 1.5 8 0"'),
})


# --- third pictures of labels that had two (group thirds3: sign, pole, counter, bathtub, mushroom ...), drawn
# for sketchbot: another kind of each, so that "replace the X" twice shows a third picture
SKETCHBOT_SVGS.update({
    "warning sign": _art(  # a yellow diamond road sign with a black border and an exclamation mark, on a grey post
        [("#3f3f3f", 'path d="M28 61h16v4H28z"'),
         ("#3f3f3f", 'path d="M36 3L64 31L36 59L8 31z"'), ("#f1b31c", 'path d="M36 9L58 31L36 53L14 31z"')],
        'path d="M36 20V34"|path d="M36 41h0"|path d="M33 56V61M39 56V61"',  # the post, where it shows
        fills=(("#9b9b9a", 'path d="M33 50h6v11h-6z"'),)),
    "striped pole": _art(  # a red and white banded post on a dark foot, a yellow cap on top
        [("#3f3f3f", 'path d="M26 60h20v5H26z"'), ("#ffffff", 'path d="M32 11h8v49h-8z"'),
         ("#d22f27", 'path d="M32 17h8v7h-8zM32 31h8v7h-8zM32 45h8v7h-8z"'),
         ("#f1b31c", 'path d="M31 11C31 7 33 5 36 5S41 7 41 11z"')]),
    "bar counter": _art(  # a wooden bar counter: a dark overhanging top, a panelled front, a brass foot rail
        [("#6a462f", 'path d="M8 60h56v4H8z"'), ("#a57939", 'path d="M6 29h60v31H6z"'),
         ("#6a462f", 'path d="M2 24h68v5H2z"'), ("#f1b31c", 'path d="M4 52h64v3H4z"')],
        'path d="M10 33h14v15H10zM29 33h14v15H29zM48 33h14v15H48z"'),
    "foam bathtub": _art(  # a blue-panelled bathtub seen from the side, foam heaped over its rim, a tap on the left
        [("#9b9b9a", 'path d="M5 34V20h9v4h-5v10z"'),
         ("#ffffff", 'path d="M12 34A5.5 5.5 0 0 1 20 27A7 7 0 0 1 33 26A5.5 5.5 0 0 1 43 27A6.5 6.5 0 0 1 55 26'
                     'A5.5 5.5 0 0 1 62 34z"'),
         ("#61b2e4", 'path d="M6 38h60v20c0 3-2 5-5 5H11c-3 0-5-2-5-5z"'), ("#d0cfce", 'path d="M3 34h66v4H3z"')],
        'path d="M10 43v14"|path d="M26 31h0M38 30h0M49 31h0"'),
    "parasol mushroom": _art(  # a tall parasol mushroom: a slender stem with a ring, a wide tan cap with scales
        [("#ffffff", 'path d="M30 34h12l2 4H28z"'),
         ("#e2b49b", 'path d="M6 28C10 16 22 9 36 9S62 16 66 28C58 31 14 31 6 28z"'),
         ("#a57939", 'ellipse cx="36" cy="12.5" rx="6" ry="3.5"'),
         *(("#a57939", f'ellipse cx="{x}" cy="{y}" rx="{rx}" ry="{ry}"') for x, y, rx, ry in (
             (20, 20, 2.5, 1.5), (52, 20, 2.5, 1.5), (28, 24, 2.5, 1.5), (44, 24, 2.5, 1.5), (13, 25.5, 2, 1.2),
             (59, 25.5, 2, 1.2)))],
        'path d="M32 29.5V34M40 29.5V34M32 38v20c-2 1-3 3-3 5h14c0-2-1-4-3-5V38"',  # the stem, where it shows
        fills=(("#ffffff", 'path d="M32 29h8v29c2 1 3 3 3 5H29c0-2 1-4 3-5z"'),)),
    "hamster cage": _art(  # a wire cage for a small pet on a green plastic tray, a carrying handle, a wheel inside
        [("#5c9e31", 'path d="M6 50h60v12c0 1.7-1.3 3-3 3H9c-1.7 0-3-1.3-3-3z"'),
         ("#9b9b9a", 'path d="M28 15V8h16v7h-3v-4H31v4z"'),
         ("#ffffff", 'path d="M9 15h54v35H9z"'),
         ("#f1b31c", 'circle cx="44" cy="33" r="11"'), ("#ffffff", 'circle cx="44" cy="33" r="7"'),
         ("#9b9b9a", 'path d="M43 33h2l4 17H39z"')],
        'path d="M15 15v35M21 15v35M27 15v35M33 15v35M39 15v35M51 15v35M57 15v35"|path d="M9 24h54"|'
        'path d="M12 57h48"'),
    "domed clock tower": _art(  # a red brick clock tower with a white cornice, a green dome, a big clock face
        [("#9b9b9a", 'path d="M19 61h34v4H19z"'), ("#ea5a47", 'path d="M24 26h24v35H24z"'),
         ("#6a462f", 'path d="M32 61V54c0-2.2 1.8-4 4-4s4 1.8 4 4v7z"'),
         ("#5c9e31", 'path d="M24 22C24 14 29 9 36 9S48 14 48 22z"'), ("#f1b31c", 'path d="M35 9V3h2v6z"'),
         ("#d0cfce", 'path d="M20 21h32v5H20z"'), ("#ffffff", 'circle cx="36" cy="36" r="7"')],
        'path d="M36 36V31M36 36l3.5 2"|path d="M28 46h3v5h-3zM41 46h3v5h-3z"'),
    "cube bookshelf": _art(  # a low white bookshelf of six open cubes, books standing and lying in them, on feet
        [("#3f3f3f", 'path d="M8 62h5v3H8zM59 62h5v3h-5z"'), ("#ffffff", 'path d="M6 22h60v40H6z"'),
         ("#d0cfce", 'path d="M9 25h16v15H9zM28 25h16v15H28zM47 25h16v15H47zM9 43h16v16H9zM28 43h16v16H28z'
                     'M47 43h16v16H47z"'),
         ("#d22f27", 'path d="M10 29h3v11h-3z"'), ("#1e50a0", 'path d="M13 28h3v12h-3z"'),
         ("#f1b31c", 'path d="M16 30h3v10h-3z"'), ("#5c9e31", 'path d="M29 36h14v4H29z"'),
         ("#e27022", 'path d="M31 32h11v4H31z"'), ("#61b2e4", 'path d="M48 28h3v12h-3z"'),
         ("#d22f27", 'path d="M51 30h3v10h-3z"'), ("#1e50a0", 'path d="M10 47h3v12h-3z"'),
         ("#5c9e31", 'path d="M13 48h3v11h-3z"'), ("#a57939", 'path d="M30 50h12v9H30z"'),
         ("#f1b31c", 'path d="M48 46h3v13h-3z"'), ("#ea5a47", 'path d="M51 48h3v11h-3z"'),
         ("#61b2e4", 'path d="M54 47h3v12h-3z"')]),
    "clay pitcher": _art(  # a round-bellied terracotta pitcher, its spout on the left, a yellow band, a handle
        [("#e27022", _limb([(47, 22), (60, 24), (61, 36), (52, 40)], 4)),
         ("#e27022", 'path d="M24 20C24 26 14 32 14 46C14 56 22 63 36 63S58 56 58 46C58 32 48 26 48 20z"'),
         ("#f1b31c", 'path d="M16 39C28 43 44 43 56 39L57.5 44C44 48 28 48 14.5 44z"'),
         ("#e27022", 'path d="M17 13L30 11H48V20H24C21 18 18 16 17 13z"')],
        'path d="M30 53h12"'),
    "sandwich cookie": _art(  # a dark chocolate sandwich cookie seen from above and aside: cream between two biscuits
        [("#6a462f", 'path d="M8 36V42c0 5 12.5 9 28 9s28-4 28-9V36c0 5-12.5 9-28 9S8 41 8 36z"'),
         ("#ffffff", 'path d="M8 32V36c0 5 12.5 9 28 9s28-4 28-9V32c0 5-12.5 9-28 9S8 37 8 32z"'),
         ("#6a462f", 'path d="M8 26V32c0 5 12.5 9 28 9s28-4 28-9V26c0 5-12.5 9-28 9S8 31 8 26z"'),
         ("#6a462f", 'ellipse cx="36" cy="26" rx="28" ry="9"')],
        'ellipse cx="36" cy="26" rx="19" ry="5.5"|path d="M36 26h0M26 26h0M46 26h0M31 23h0M41 23h0M31 29h0M41 29h0"'),
    # a portrait in a gold frame: head and shoulders of a dark-haired woman on green (the frame and its canvas
    # first, then the sitter over them: her long hair and neck show only round her face and shoulders)
    "framed portrait": tuple("".join(layers) for layers in zip(
        _art([("#f1b31c", 'path d="M14 6h44v60H14z"'), ("#5c9e31", 'path d="M19 11h34v50H19z"')]),
        _art([("#1e50a0", 'path d="M23 61c0-12 5.5-19 13-19s13 7 13 19z"'),
              ("#e2b49b", 'ellipse cx="36" cy="30" rx="6.5" ry="8"')],
             'path d="M33.5 29h0M38.5 29h0"|path d="M34 34c1.3.8 2.7.8 4 0"|'
             'path d="M26 46C25 34 27 18 36 18S47 34 46 46M26 46h2M44 46h2"|path d="M33.5 37.5V42.5M38.5 37.5V42.5"',
             fills=(("#6a462f", 'path d="M26 46C25 34 27 18 36 18S47 34 46 46z"'),
                    ("#e2b49b", 'path d="M33.5 34h5v10h-5z"'))), strict=True)),
})


def _pulled(x: float, y: float, w: float, h: float, turn: float = 0) -> str:
    """A pillow's outline with its corners pulled out, w x h from (x, y), turned by ``turn`` degrees."""
    d, e = w / 6, h / 3
    return (f'path d="M{_num(x)} {_num(y)}c{_num(d)} 3 {_num(w - d)} 3 {_num(w)} 0-2.5 {_num(e)}-2.5 {_num(h - e)} 0 '
            f'{_num(h)}-{_num(d)}-3-{_num(w - d)}-3-{_num(w)} 0 2.5-{_num(e)} 2.5-{_num(h - e)} 0-{_num(h)}z" '
            f'transform="rotate({_num(turn)} {_num(x + w / 2)} {_num(y + h / 2)})"')


SKETCHBOT_SVGS.update({  # third pictures for library labels that had two (group 1 of the thirds)
    "iron railings": _art(  # iron railings on a low brick wall: black bars with spear tips, a rail near the top
        [("#d22f27", 'path d="M3 50h66v13H3z"'),
         *[("#3f3f3f", f'path d="M{x} 50V22l2.5-7 2.5 7v28z"') for x in (6, 17, 28, 39, 50, 61)],
         ("#3f3f3f", 'path d="M4 24h64v4H4z"'), ("#3f3f3f", 'path d="M4 42h64v3H4z"')],
        'path d="M3 56.5h66M14 50v6.5M30 50v6.5M46 50v6.5M62 50v6.5M22 56.5V63M38 56.5V63M54 56.5V63"'),
    "blue-rimmed plate": _art(  # a dinner plate seen from higher up: a blue band round its rim, a white well
        [("#ffffff", 'ellipse cx="36" cy="39" rx="32" ry="17"'),
         ("#61b2e4", 'ellipse cx="36" cy="39" rx="27" ry="13.5"'),
         ("#ffffff", 'ellipse cx="36" cy="39.5" rx="20" ry="9.5"')],
        'path d="M4 39v3c0 9.4 14.3 17 32 17s32-7.6 32-17v-3"',
        fills=(("#9b9b9a", 'path d="M4 39v3c0 9.4 14.3 17 32 17s32-7.6 32-17v-3z"'),)),
    "laundry basket": _art(  # a tall wicker laundry basket seen a little from above: its open top, the weave
        [("#f1b31c", 'path d="M8 16h56l-6 45c0 3-2 4-5 4H19c-3 0-5-1-5-4z"'),
         ("#a57939", 'ellipse cx="36" cy="16" rx="28" ry="7"'),
         ("#6a462f", 'ellipse cx="36" cy="16" rx="23" ry="4.5"')],
        'path d="M10.5 36c16 4 35 4 51 0M12 48c15 4 33 4 48 0M13.5 58c14 3 31 3 45 0"|'
        'path d="M17 25v10M26.5 26v11M36 26v12M45.5 26v11M55 25v10'
        'M17 38v10M26 40v11M35 41v11M44 41v11M53 39v11M21 50v9M30 52v9M39 52v9M48 52v9"'),
    "round wall mirror": _art(  # a round mirror in a wooden frame, hung on a cord from a nail
        [("#a57939", 'circle cx="36" cy="40" r="25"'),
         ("#92d3f5", 'circle cx="36" cy="40" r="19"'),
         ("#3f3f3f", 'circle cx="36" cy="5" r="2"')],
        'path d="M20 22L36 5L52 22"|path d="M24 40c0-7 5-12 12-13M28 50l14-18M34 54l12-15"'),
    "two-scoop cone": _art(  # an ice cream cone with two scoops, strawberry over chocolate, on a waffle cone
        [("#f1b31c", 'path d="M20 38h32L38.5 67c-1 2-4 2-5 0z"'),
         ("#a57939", 'path d="M17 38c-3-2-3-6 0-8 0-8 6-12 12-12h14c6 0 12 4 12 12 3 2 3 6 0 8-2 2-4 0-6 2-2-2-5 0-7-2'
                     '-2 2-5 2-7 0-2 2-5 2-7 0-2 2-4 0-6 0-2 2-4 0-5 0z"'),
         ("#ffa7c0", 'path d="M21 24c-3-10 6-18 15-18s18 8 15 18c-3 2-6 0-8 2-2-2-5-2-7 0-2-2-5-2-7 0-2-2-5 0-8-2z"')],
        'path d="M25 44l14 14M32 42l10 10M47 44l-14 14M40 42l-10 10"|path d="M30 12c2-2 4-2 6-2"'),
    "flat rock": _art(  # a wide flat rock, a slab with a sloping top face, a crack down its side
        [("#9b9b9a", 'path d="M3 50L8 34L24 28L50 27L64 33L69 50L64 60H8z"'),
         ("#d0cfce", 'path d="M8 34L24 28L50 27L64 33L56 39L16 40z"')],
        'path d="M16 40L8 34M56 39L64 33M16 40L12 60M56 39L60 60"|path d="M34 40L31 47L35 52L33 60"'),
    "potted topiary": _art(  # a topiary bush clipped to a ball, on a short trunk in a terracotta pot
        [("#e27022", 'path d="M21 52h30l-4 13H25z"'),
         ("#d22f27", 'path d="M19 48h34v5H19z"'),
         ("#5c9e31", _frilled_ellipse(36, 25, 20, 18, 11, 0.07))],
        'path d="M34 43.5V48M38 43.5V48"|path d="M25 19c2-3 5-4 8-4.5M47 26c1 2 1 4 0 6M24 32c1 2 3 3 5 3.5"',
        fills=(("#6a462f", 'path d="M34 38h4v10h-4z"'),)),
    "two pillows": _art(  # two pillows with their corners pulled out, a pale blue one lying on a white one
        [("#ffffff", _pulled(6, 38, 60, 25)), ("#92d3f5", _pulled(14, 19, 46, 22, -4))],
        'path d="M11 43c3 2 5 4 6 6M61 43c-3 2-5 4-6 6M11 58c3-2 5-4 6-6M61 58c-3-2-5-4-6-6"|'
        'path d="M19 20c3 2 5 4 6 6M54 20c-3 2-5 4-6 6M19 34c3-2 5-4 6-6M54 34c-3-2-5-4-6-6" '
        'transform="translate(0 5) rotate(-4 37 25)"'),
    "closed curtain": _art(  # a blue curtain drawn closed, hanging in folds from rings on a rod, its hem wavy
        [("#1e50a0", 'path d="M8 12H64V62C60 65 56 65 52 62C48 65 44 65 40 62C36 65 32 65 28 62C24 65 20 65 16 62'
                     'C13 65 10 65 8 62z"'),
         ("#f1b31c", 'circle cx="4" cy="9" r="3"'), ("#f1b31c", 'circle cx="68" cy="9" r="3"'),
         ("#a57939", 'path d="M6 7h60v4H6z"')],
        'path d="M16 12V62M28 12V62M40 12V62M52 12V62"|path d="M22 16V58M34 16V58M46 16V58M58 16V58"'),
    "resting duck": _art(  # a mallard sitting low as on water, head on the left: a green head, brown breast, grey body
        [("#d0cfce", 'path d="M22 42C24 34 34 32 46 33C54 33 62 30 68 26C68 36 64 46 56 52C48 56 32 57 26 54C22 51 '
                     '21 46 22 42z"'),
         ("#6a462f", 'path d="M22 42C22 36 26 33 30 33C33 38 32 46 28 53C24 51 21 47 22 42z"'),
         ("#5c9e31", 'path d="M22 34C20 28 18 24 16 20C15 14 19 9 24 9C29 9 32 13 31 18C30 23 30 28 32 34z"'),
         ("#f1b31c", 'path d="M17 15L7 18C6 20 8 21 10 21L17 20z"')],
        'path d="M24 15h0"|path d="M42 38C50 38 58 36 64 32M40 44C48 45 56 43 62 38"'),
    "stone church": _art(  # a stone church from the side: a tower and spire on the left, a long nave, arched windows
        [("#d0cfce", 'path d="M26 34H66V64H26z"'),
         ("#d22f27", 'path d="M24 36L34 22H60L68 36z"'),
         ("#d0cfce", 'path d="M8 26H26V64H8z"'),
         ("#3f3f3f", 'path d="M6 27L17 9L28 27z"'),
         ("#f1b31c", 'path d="M16 1h2v3h3v2h-3v4h-2V6h-3V4h3z"'),
         ("#a57939", 'path d="M12 64V52c0-3 2-5 5-5s5 2 5 5v12z"'),
         ("#61b2e4", 'path d="M33 52V44c0-2 1.5-3.5 3.5-3.5S40 42 40 44v8z"'),
         ("#61b2e4", 'path d="M44.5 52V44c0-2 1.5-3.5 3.5-3.5S51.5 42 51.5 44v8z"'),
         ("#61b2e4", 'path d="M56 52V44c0-2 1.5-3.5 3.5-3.5S63 42 63 44v8z"'),
         ("#ffffff", 'circle cx="17" cy="35" r="4"')],
        'path d="M17 32.5V35H19"'),
    "wellington boot": _art(  # a green rubber wellington boot in profile, toe on the left: a tall leg, a thick sole
        [("#5c9e31", 'path d="M30 4H54V48C60 50 62 54 62 58V62H8V56C8 50 14 47 22 46C27 45 30 42 30 38z"'),
         ("#3f3f3f", 'path d="M8 62H62V67H8z"'),
         ("#3f3f3f", 'path d="M28 4H56V10H28z"')],
        'path d="M36 14c1 8 1 16 0 24"'),
    "covered wagon": _art(  # a covered wagon in profile, its pole on the left: a white canvas on hoops, big wheels
        [("#ffffff", 'path d="M16 40C12 26 14 12 20 8C30 6 48 6 58 8C64 12 66 26 62 40z"'),
         ("#a57939", 'path d="M12 38H66V48H12z"'),
         ("#6a462f", 'path d="M12 44L2 52L4 54L14 48z"'),
         ("#a57939", 'circle cx="22" cy="54" r="9"'), ("#a57939", 'circle cx="54" cy="53" r="11"')],
        'path d="M28 7C26 18 26 30 28 38M39 6.5V38M50 7C52 18 52 30 50 38"|'
        'path d="M22 45v18M13 54h18M54 42v22M43 53h22M15.5 47.5l13 13M28.5 47.5l-13 13M46 45l16 16M62 45l-16 16"|'
        'circle cx="22" cy="54" r="2"|circle cx="54" cy="53" r="2"'),
})


# --- third pictures, round thirds12 (issue 12: "a second and third picture for every label that has one", so that
# "replace the X" twice shows three pictures): another kind or view of things, toys and tools that had two, drawn for
# sketchbot. _thirds12_seams projects a ball's seams (closed curves on the sphere: circles, a tennis ball's) turned
# in 3-D onto its face, keeping what is on the near side, as open pen lines over the ball's disc.
def _thirds12_circle(axis: tuple[float, float, float], rad: float, n: int = 96) -> list[tuple[float, float, float]]:
    """A circle on the unit sphere round ``axis`` at angular radius ``rad``, closed (n + 1 points)."""
    norm = math.sqrt(sum(c * c for c in axis))
    a = tuple(c / norm for c in axis)
    u = (-a[1], a[0], 0.0) if abs(a[2]) < 0.9 else (0.0, -a[2], a[1])
    un = math.sqrt(sum(c * c for c in u))
    u = tuple(c / un for c in u)
    v = (a[1] * u[2] - a[2] * u[1], a[2] * u[0] - a[0] * u[2], a[0] * u[1] - a[1] * u[0])
    return [tuple(math.cos(rad) * a[i] + math.sin(rad) * (math.cos(t) * u[i] + math.sin(t) * v[i]) for i in range(3))
            for t in (2 * math.pi * k / n for k in range(n + 1))]


def _thirds12_tennis_seam(a: float = 0.7, n: int = 120) -> list[tuple[float, float, float]]:
    """A tennis ball's seam on the unit sphere, closed: (a cos t + b cos 3t, a sin t - b sin 3t, 2 sqrt(ab) sin 2t)
    with a + b = 1, which lies on the sphere for every t."""
    b, c = 1 - a, 2 * math.sqrt(a * (1 - a))
    return [(a * math.cos(t) + b * math.cos(3 * t), a * math.sin(t) - b * math.sin(3 * t), c * math.sin(2 * t))
            for t in (2 * math.pi * k / n for k in range(n + 1))]


def _thirds12_runs(curves: list[list[tuple[float, float, float]]], tilt: float, turn: float, roll: float = 0.0,
                   cx: float = 36, cy: float = 36, r: float = 28, near: float = 0.0) -> list[list[tuple[float, float]]]:
    """Seams of a ball of radius ``r`` at (cx, cy): each a closed curve on the unit sphere, the ball turned ``tilt``
    degrees about the horizontal axis, then ``turn`` about the vertical, then ``roll`` in the picture's plane; the
    visible runs of each (those on the near half, ``near`` of the radius in front of the middle or more: a run that
    turns to follow the rim there is left out) as polylines in the picture."""
    ct, st = math.cos(math.radians(tilt)), math.sin(math.radians(tilt))
    cu, su = math.cos(math.radians(turn)), math.sin(math.radians(turn))
    cr, sr = math.cos(math.radians(roll)), math.sin(math.radians(roll))
    runs: list[list[tuple[float, float]]] = []
    for curve in curves:
        pts = []
        for p in curve:
            y, z = p[1] * ct - p[2] * st, p[1] * st + p[2] * ct  # tilt about x
            x, z = p[0] * cu + z * su, -p[0] * su + z * cu  # turn about y
            pts.append((x, y, z))
        start = next((i for i, q in enumerate(pts) if q[2] < 0), None)
        order = pts if start is None else pts[start:] + pts[1:start + 1]
        run: list[tuple[float, float]] = []
        for x, y, z in order:
            if z >= near:
                run.append((cx + r * (x * cr - y * sr), cy + r * (x * sr + y * cr)))
            elif run:
                runs.append(run)
                run = []
        if run:
            runs.append(run)
    return [run for run in runs if len(run) > 1]


def _thirds12_polyline(run: list[tuple[float, float]]) -> str:
    return 'path d="M' + "L".join(f"{_num(x)} {_num(y)}" for x, y in run) + '"'


def _thirds12_seams(curves: list[list[tuple[float, float, float]]], tilt: float, turn: float, roll: float = 0.0,
                    cx: float = 36, cy: float = 36, r: float = 28) -> str:
    """The visible seams (_thirds12_runs) as open pen lines, "|"-joined (elements without paint)."""
    return "|".join(_thirds12_polyline(run) for run in _thirds12_runs(curves, tilt, turn, roll, cx, cy, r))


def _thirds12_inside(run: list[tuple[float, float]], margin: float, cx: float = 36, cy: float = 36,
                     r: float = 28) -> list[list[tuple[float, float]]]:
    """The pieces of a run ``margin`` or more inside the ball's rim (so a band that wide stays on the ball)."""
    pieces: list[list[tuple[float, float]]] = [[]]
    for x, y in run:
        if math.hypot(x - cx, y - cy) <= r - margin:
            pieces[-1].append((x, y))
        elif pieces[-1]:
            pieces.append([])
    return [p for p in pieces if len(p) > 1]


def _thirds12_band(run: list[tuple[float, float]], half: float, cx: float = 36, cy: float = 36,
                   r: float = 28) -> list[str]:
    """The two edges of a band ``half`` either side of a seam's run (a tennis ball's white seam), as open lines,
    each cut where it leaves the ball's disc."""
    pieces: list[list[tuple[float, float]]] = []
    for side in (-1, 1):
        pts: list[tuple[float, float]] = []
        for i, (x, y) in enumerate(run):
            (ax, ay), (bx, by) = run[max(i - 1, 0)], run[min(i + 1, len(run) - 1)]
            n = math.hypot(bx - ax, by - ay) or 1.0
            q = (x - side * half * (by - ay) / n, y + side * half * (bx - ax) / n)
            if math.hypot(q[0] - cx, q[1] - cy) < r - 0.5:
                pts.append(q)
            elif pts:
                pieces.append(pts)
                pts = []
        pieces.append(pts)
    return [_thirds12_polyline(pts) for pts in pieces if len(pts) > 1]


_T12_TENNIS = _thirds12_runs([_thirds12_tennis_seam()], tilt=15, turn=45, roll=45)

SKETCHBOT_SVGS.update({
    "upright classical guitar": _art(  # a classical guitar standing upright, seen from the front: a pale spruce top
        # in a figure of eight, a dark fingerboard with frets, the sound hole in its rosette, the bridge, a slotted
        # headstock with its pegs (the acoustic and the electric ones lie slanted)
        [("#6a462f", 'path d="M31.5 3H40.5L40 14H32z"'),
         *(("#d0cfce", f'circle cx="{x}" cy="{y}" r="1.4"') for x in (29.5, 42.5) for y in (6, 10)),
         ("#6a462f", 'path d="M32.5 14H39.5V30.3H32.5z"'),
         ("#debb90", 'path d="M36 30C28 30 23 33 23 39C23 44 27 46 27 49C27 51 20 53 20 59C20 66 27 69 36 69'
                     'C45 69 52 66 52 59C52 53 45 51 45 49C45 46 49 44 49 40C49 33 44 30 36 30z"'),
         ("#a57939", 'circle cx="36" cy="46.5" r="7"'), ("#3f3f3f", 'circle cx="36" cy="46.5" r="4.3"'),
         ("#6a462f", 'path d="M32.5 30.3H39.5V39H32.5z"'),
         ("#6a462f", 'rect x="28.5" y="57.5" width="15" height="4" rx="1"')],
        'path d="M32.5 18H39.5M32.5 22H39.5M32.5 26H39.5M32.5 34.5H39.5"|path d="M35 42.5V57.5M37 42.5V57.5"'),
    "brass moroccan teapot": _art(  # a tall brass teapot of Moroccan tea: a pear-shaped body on a foot, a long
        # spout curving up on the left, a handle on the right, a pointed lid with a knob, engraved bands
        [("#f1b31c", 'path d="M21.6 57.2C7 52 8 32 5 20.5L9 18.5C14 30 13 42 19.2 46.8z"'),
         ("#e27022", 'path d="M49.8 39C62 36 64 57 51.2 55.9L52.3 53.1C57 53 57 45 52.5 45.2z"'),
         ("#f1b31c", 'path d="M26 68H46L44 62H28z"'),
         ("#f1b31c", 'path d="M28 62C17 58 16 43 26 35H46C56 43 55 58 44 62z"'),
         ("#e27022", 'rect x="26" y="31" width="20" height="4" rx="1"'),
         ("#f1b31c", 'path d="M28.5 31C31 25 34 20 36 16C38 20 41 25 43.5 31z"'),
         ("#f1b31c", 'circle cx="36" cy="14" r="2"')],
        'path d="M20 44H52"|path d="M20 53H52"|path d="M29 49.5l2.3-2 2.3 2 2.3-2 2.3 2 2.3-2 2.3 2 2.3-2"|'
        'path d="M31.5 25H40.5"'),
    "turned basketball": _art(  # a worn basketball turned: its seams seen obliquely (OpenMoji's faces us square),
        # a darker orange leather
        [("#e27022", 'circle cx="36" cy="36" r="28"')],
        _thirds12_seams([_thirds12_circle((1, 0, 0), math.pi / 2), _thirds12_circle((0, 1, 0), math.pi / 2),
                         _thirds12_circle((1, 0, 0), 0.85), _thirds12_circle((-1, 0, 0), 0.85)],
                        tilt=30, turn=-8, roll=-30)),
    "heart balloon": _art(  # a heart-shaped foil balloon, its knotted neck and a ribbon curling down from it
        [("#d22f27", 'path d="M35.2 57.5C33 61 39 63.5 36.5 66.5S33.5 69 35.5 71L34 71.8C31.5 69 35 67 36.8 64.5'
                     'S31.5 60.5 33.8 57.5z"'),
         ("#e67a94", 'path d="M33 54H39L37.6 58.2H34.4z"'),
         ("#e67a94", 'path d="M36 14C34 8 28.5 4 21 4C12.5 4 6 10.5 6 20C6 33 21 42.5 36 54C51 42.5 66 33 66 20'
                     'C66 10.5 59.5 4 51 4C43.5 4 38 8 36 14z"')],
        'path d="M14 17C15 13 18 10.5 22 10.5"'),
    "leather satchel briefcase": _art(  # a satchel briefcase: a tan leather case under a dark brown flap, two
        # straps down the flap buckled on the front, a handle on top (the others are hard cases with latches)
        [("#6a462f", 'path d="M27 18C27 9 45 9 45 18H41C41 13.5 31 13.5 31 18z"'),
         ("#a57939", 'rect x="8" y="18" width="56" height="44" rx="4"'),
         ("#6a462f", 'path d="M8 22C8 19.5 10 18 12 18H60C62 18 64 19.5 64 22V36C64 38.5 62 40 59.5 40H12.5'
                     'C10 40 8 38.5 8 36z"'),
         *(part for x in (18, 47) for part in (
             ("#a57939", f'path d="M{x} 22H{x + 7}V33H{x}z"'), ("#a57939", f'path d="M{x} 40H{x + 7}V48H{x}z"'),
             ("#f1b31c", f'rect x="{x - 1.5}" y="32" width="10" height="7" rx="1"')))],
        'path d="M21.5 32V39M50.5 32V39"|path d="M12 56H60"'),
    "landscape tablet": _art(  # a white tablet held landscape: its screen of app icons, the camera at one end
        # and the home button at the other (the others stand upright)
        [("#ffffff", 'rect x="3" y="14" width="66" height="44" rx="5"'),
         ("#92d3f5", 'rect x="10" y="18" width="52" height="36" rx="1"'),
         *((c, f'rect x="{x}" y="{y}" width="8" height="8" rx="2"') for (x, y), c in zip(
             ((15, 23), (26, 23), (37, 23), (48, 23), (15, 37), (26, 37), (37, 37), (48, 37)),
             ("#d22f27", "#f4aa41", "#5c9e31", "#1e50a0", "#b399c8", "#fcea2b", "#ffffff", "#e67a94"), strict=True))],
        'circle cx="6.5" cy="36" r="0.6"|circle cx="65.5" cy="36" r="1.6"'),
    "top-loading washer": _art(  # a top-loading washing machine seen from above and to the left: its front, side
        # and top, the drum's round opening in the top, the control panel rising at the back with its dials (the
        # others load from the front), a red sock hanging out over its front; the edges the sock hides not drawn
        [("#d0cfce", 'path d="M22 21V11H62V21z"'),
         ("#d0cfce", 'path d="M50 31L62 21V57L50 67z"'),
         ("#d22f27", 'path d="M27.5 27.5V38C27.5 41 29.5 43 32.5 43H38C40.5 43 41 39 38.5 38.5H33.5V28'
                     'C31.5 28.5 29.5 28.3 27.5 27.5z"'),
         ("#61b2e4", 'circle cx="54" cy="16" r="3"'), ("#3f3f3f", 'circle cx="27" cy="16" r="2.6"'),
         ("#9b9b9a", 'rect x="33" y="14" width="14" height="4" rx="1"')],
        'path d="M27.5 31H10L22 21H62L50 31H33.5"|path d="M10 31V67H50V31"|'
        'path d="M33.5 29.57A12 3.6 0 1 0 27.5 28.81"|path d="M10 62H50"',
        fills=(("#ffffff", 'path d="M10 31L22 21H62L50 31z"'), ("#9b9b9a", 'ellipse cx="35" cy="26" rx="12" ry="3.6"'),
               ("#ffffff", 'rect x="10" y="31" width="40" height="36"'))),
    "cathedral radio": _art(  # a wooden cathedral radio of the thirties: a tall arched cabinet, its cloth grille
        # behind arched fretwork, a half-round dial and two knobs, on a plinth
        [("#a57939", 'path d="M10 64V36C10 16 22 6 36 6S62 16 62 36V64z"'),
         ("#debb90", 'path d="M18 47V36C18 22 26 14 36 14S54 22 54 36V47z"'),
         ("#fcea2b", 'path d="M28 60C28 55 31.5 52 36 52S44 55 44 60z"'),
         ("#3f3f3f", 'circle cx="19" cy="57" r="3.2"'), ("#3f3f3f", 'circle cx="53" cy="57" r="3.2"'),
         ("#6a462f", 'rect x="7" y="64" width="58" height="5" rx="1"')],
        'path d="M29 16.5V47M36 14V47M43 16.5V47"|path d="M36 60L39 54.5"'),
    "dot matrix printer": _art(  # a computer printer of the eighties: a low grey case, its fan-fold paper with
        # the feed holes down both edges and a printed page rising out of the top, a knob on the side
        [("#ffffff", 'path d="M15 37V7H57V37z"'),
         ("#d0cfce", 'path d="M6 40C6 38 8 36 10 36H62C64 36 66 38 66 40V60C66 62 64 63 62 63H10C8 63 6 62 6 60z"'),
         ("#3f3f3f", 'rect x="12" y="44" width="48" height="4" rx="1"'),
         ("#61b2e4", 'circle cx="59" cy="55" r="2.2"'),
         ("#9b9b9a", 'rect x="1.5" y="43" width="4.5" height="8" rx="1"')],
        "|".join(f'circle cx="{x}" cy="{y}" r="0.5"' for x in (18, 54) for y in (11, 16, 21, 26, 31))
        + '|path d="M15 22H57"|path d="M22 11H46M22 15H50M22 26H44M22 30H49"|path d="M12 58H40"'),
    "gas grill": _art(  # a gas barbecue from the front: a black hood with a thermometer and a handle, side
        # shelves, the knobs under the hood, a cabinet of two doors on wheels (the others burn charcoal)
        [("#d0cfce", 'rect x="2" y="30" width="10" height="4" rx="1"'),
         ("#d0cfce", 'rect x="60" y="30" width="10" height="4" rx="1"'),
         ("#3f3f3f", 'path d="M12 30V24C12 16 22 11 36 11S60 16 60 24V30z"'),
         ("#ffffff", 'circle cx="36" cy="18.5" r="3"'),
         ("#d0cfce", 'rect x="24" y="24" width="24" height="3" rx="1.5"'),
         ("#9b9b9a", 'rect x="12" y="30" width="48" height="8"'),
         *(("#3f3f3f", f'circle cx="{x}" cy="34" r="2"') for x in (24, 36, 48)),
         ("#3f3f3f", 'circle cx="19" cy="65" r="3.5"'), ("#3f3f3f", 'circle cx="53" cy="65" r="3.5"'),
         ("#d0cfce", 'rect x="14" y="38" width="44" height="24"')],
        'path d="M36 38V62"|path d="M32 44V56M40 44V56"|path d="M36 18.5L37.8 16.4"'),
    "angle broom": _art(  # a household broom standing upright: a blue handle, a red head and bristles cut at a
        # slant (the others are a besom and a push broom)
        [("#1e50a0", 'rect x="34" y="3" width="4" height="40" rx="1.5"'),
         ("#fcea2b", 'path d="M23 50H49L53 68L19 62z"'),
         ("#d22f27", 'path d="M25 43H47L49 50H23z"')],
        'path d="M29 51L27.5 62.5M35 51L35 64.5M41 51L42.5 66"|'
        'circle cx="36" cy="6.5" r="0.8"'),
    "snow shovel": _art(  # a snow shovel standing upright: a D-grip, a wooden shaft and a wide blue scoop with
        # ribs and a metal wear strip along its edge (the others dig)
        [("#3f3f3f", 'path fill-rule="evenodd" d="M32 3H40C42 3 43 4 43 6V12C43 13 42 14 40 14H32C30 14 29 13 29 12'
                     'V6C29 4 30 3 32 3zM33 6V10.5H39V6z"'),
         ("#a57939", 'rect x="34" y="14" width="4" height="28"'),
         ("#3f3f3f", 'path d="M31 42H41L43 48H29z"'),
         ("#61b2e4", 'path d="M12 48C20 46.5 52 46.5 60 48L64 65H8z"'),
         ("#9b9b9a", 'path d="M8 65H64V69H8z"')],
        'path d="M31 50L28 63M36 50V63M41 50L44 63"'),
    "kokeshi doll": _art(  # a Japanese kokeshi: a turned wooden doll, a round head with black hair and a cylinder
        # body painted with flowers, no arms or legs
        [("#d22f27", 'path d="M26 33H46L48 66C48 68 46.5 69 44.5 69H27.5C25.5 69 24 68 24 66z"'),
         ("#fcea2b", 'circle cx="31" cy="45" r="3"'), ("#ffffff", 'circle cx="41" cy="54" r="3"'),
         ("#fcea2b", 'circle cx="32" cy="62" r="2.6"'),
         ("#fadcbc", 'circle cx="36" cy="20" r="13"'),
         ("#3f3f3f", 'path d="M23 20A13 13 0 0 1 49 20C46 15 40.5 14.5 36 17.5C31.5 14.5 26 15 23 20z"')],
        'path d="M29 22.5C30.5 23.5 32 23.5 33.5 22.5M38.5 22.5C40 23.5 41.5 23.5 43 22.5"|'
        'path d="M34.5 27.3C35.5 28 36.5 28 37.5 27.3"|path d="M25.3 38H46.6"'),
    "wheeled fire extinguisher": _art(  # a big fire extinguisher on a wheeled trolley: a red cylinder with a white
        # label, its hose round the left side to a black nozzle, the trolley's handle and a wheel on the right
        [("#3f3f3f", 'path d="M49 55L54 10H58L53 55z"'), ("#3f3f3f", 'rect x="49" y="6" width="16" height="4" rx="2"'),
         ("#3f3f3f", 'path d="M27 9C10 7 7 30 9 50H12.5C11 30 13 12 27 12.5z"'),
         ("#3f3f3f", 'path d="M8 50H14L13.5 58H8.5z"'),
         ("#9b9b9a", 'rect x="27" y="7" width="9" height="7" rx="1"'),
         ("#d22f27", 'rect x="16" y="14" width="30" height="50" rx="8"'),
         ("#ffffff", 'rect x="22" y="30" width="18" height="16" rx="1"'),
         ("#3f3f3f", 'circle cx="54" cy="62" r="7"'), ("#d0cfce", 'circle cx="54" cy="62" r="2.5"')],
        'path d="M26 35H36M26 39H36M26 43H33"'),
    "square motorcycle plate": _art(  # a motorcycle's squarer number plate: two rows, "KR" over "508", inside a
        # border, bolted at its four corners (the others are a car's long plates, in one row)
        [("#ffffff", 'rect x="9" y="13" width="54" height="46" rx="4"'),
         *(("#9b9b9a", f'circle cx="{x}" cy="{y}" r="1.5"') for x in (16.5, 55.5) for y in (20.5, 51.5))],
        'rect x="12.5" y="16.5" width="47" height="39" rx="2"|'
        'path d="M24 21V33M31 21L24 28M26.5 25.5L31 33"|path d="M39 33V21H43.5C45.7 21 47 22.5 47 24.5S45.7 28 43.5 28'
        'H39M43 28L47 33"|path d="M28.5 39H22.5V44.5C23.5 43.8 24.7 43.5 25.7 43.5C28.1 43.5 29.5 45.2 29.5 47.3'
        'S28.1 51 25.7 51C24.3 51 23.2 50.4 22.5 49.5"|ellipse cx="36" cy="45" rx="3.5" ry="6"|'
        'circle cx="46.5" cy="42" r="2.8"|circle cx="46.5" cy="48" r="3.2"'),
    "roll on a holder": _art(  # a roll of toilet paper on a wall holder, seen from the front: the roll lying on its
        # side, its end and core on the left, the chrome bracket on the right, a sheet hanging down its front with its
        # perforation (the others stand on end); the roll's edge behind the sheet is not drawn
        [("#d0cfce", 'rect x="63" y="21" width="6" height="24" rx="1"'),
         ("#d0cfce", 'rect x="55" y="30" width="8" height="6"'),
         ("#ffffff", 'ellipse cx="17" cy="33" rx="6" ry="13"'), ("#d0cfce", 'ellipse cx="17" cy="33" rx="2" ry="4.5"'),
         ("#ffffff", 'path d="M22 40H54V64H22z"')],
        'path d="M17 20H56V46H54M22 46H17"|path stroke-dasharray="2.5 2" d="M23.5 55H52.5"',
        fills=(("#ffffff", 'path d="M17 20H56V46H17z"'),)),
    "tennis ball turned": tuple(layer + extra for layer, extra in zip(_art(  # a tennis ball turned so that its
        # seam waves across its upper half and curls round its foot (the others show it as a U or round two sides),
        # a white band between two pen lines; the band's white is colour alone, inside the ball's outline
        [("#fcea2b", 'circle cx="36" cy="36" r="28"')],
        "|".join(edge for run in _T12_TENNIS for edge in _thirds12_band(run, 2.2))), (
        "".join(f'<{_thirds12_polyline(run)} fill="none" stroke="#ffffff" stroke-width="4.4"/>'
                for seam in _T12_TENNIS for run in _thirds12_inside(seam, 2.6)),
        ""), strict=True)),
    "angled urinal": _art(  # a wall-hung urinal seen from the front and to the left: its white front, the left
        # side running back to the wall in grey, the deep basin under its hood, the flush pipe and valve above
        # (the others are seen square from the front)
        [("#9b9b9a", 'rect x="40.5" y="7.6" width="3" height="5.4"'), ("#9b9b9a", 'path d="M44.9 3.5H51V6.5H44.9z"'),
         ("#d0cfce", 'circle cx="42" cy="5" r="3"'),
         ("#d0cfce", 'path d="M28 13L20 9V42C20 52 25 60 33 63L38 64C31 60 28 53 28 44z"'),
         ("#ffffff", 'path d="M28 13H52C55 13 56 15 56 18V42C56 54 50 64 42 64S28 54 28 44z"'),
         ("#d0cfce", 'path d="M32 30H52V43C52 51 48 57 42 57S32 51 32 43z"')],
        'circle cx="42" cy="50" r="1.2"'),
})


# --- Third pictures, round thirds6 (issue 12: "a second and third picture for every label that has one", so that
# "replace the X" twice shows three pictures): food, plants and things outside COCO that had two, drawn for
# sketchbot, each another kind or view of the thing.
def _t6_heart(cx: float, top: float, s: float, dy: float = 0.0) -> str:
    """A heart 64 x 53 times ``s`` whose top is at ``top`` (an element without paint); ``dy`` lowers its lower
    contour alone, so that the heart and that strip between the two contours make a box's wall."""
    def p(x: float, y: float, low: bool = False) -> str:
        return f"{_num(cx + (x - 36) * s)} {_num(top + (y - 7) * s + (dy if low else 0))}"

    return (f'path d="M{p(36, 20)}C{p(34, 12)} {p(28, 7)} {p(20, 7)}C{p(11, 7)} {p(4, 14)} {p(4, 24)}'
            f'C{p(4, 38, True)} {p(20, 48, True)} {p(36, 60, True)}C{p(52, 48, True)} {p(68, 38, True)} {p(68, 24)}'
            f'C{p(68, 14)} {p(61, 7)} {p(52, 7)}C{p(44, 7)} {p(38, 12)} {p(36, 20)}z"')


def _t6_heart_wall(cx: float, top: float, s: float, depth: float) -> str:
    """The side wall under _t6_heart(cx, top, s): its lower contour and the same ``depth`` lower, closed."""
    def p(x: float, y: float, d: float = 0.0) -> str:
        return f"{_num(cx + (x - 36) * s)} {_num(top + (y - 7) * s + d)}"

    return (f'path d="M{p(4, 24)}C{p(4, 38)} {p(20, 48)} {p(36, 60)}C{p(52, 48)} {p(68, 38)} {p(68, 24)}'
            f'V{_num(top + 17 * s + depth)}C{p(68, 38, depth)} {p(52, 48, depth)} {p(36, 60, depth)}'
            f'C{p(20, 48, depth)} {p(4, 38, depth)} {p(4, 24, depth)}z"')


def _t6_nest(cx: float, cy: float, r0: float, r1: float, turns: float, squash: float, n: int = 60) -> str:
    """A spiral line squashed to ``squash`` of its width (an element without paint): spaghetti twirled into a nest
    seen from above at a slant."""
    pts = []
    for k in range(n):
        a = k / (n - 1) * turns * 2 * math.pi
        r = r0 + (r1 - r0) * k / (n - 1)
        pts.append(f"{_num(cx + r * math.cos(a))} {_num(cy + squash * r * math.sin(a))}")
    return 'path d="M' + "L".join(pts) + '"'

def _t6_mound(cx: float, base: float, rx: float, ry: float, bumps: int, depth: float) -> str:
    """A heap with a bumpy top over a straight base (an element without paint): the upper half of an ellipse
    whose radius swells ``bumps`` times by ``depth``, closed along the base, where the bowl's rim hides it."""
    pts = []
    for k in range(bumps * 8 + 1):
        t = math.pi * (1 + k / (bumps * 8))
        f = 1 + depth * abs(math.sin(bumps * (t - math.pi)))
        pts.append((cx + rx * math.cos(t) * (1 if k in (0, bumps * 8) else f), base + ry * f * math.sin(t)))
    return 'path d="M' + "L".join(f"{_coord(x)} {_coord(y)}" for x, y in pts) + 'z"'


def _t6_lobed_leaf(cx: float, base: float, length: float, width: float, lobes: int, depth: float) -> str:
    """An oak leaf standing on its stalk (an element without paint): an outline from the stalk up to the tip
    and down again, its half-width swelling into ``lobes`` rounded lobes a side, cut in by ``depth``, the right
    side's lobes half a lobe higher than the left's, as an oak's alternate."""
    n = lobes * 12

    def half(phase: float) -> list[tuple[float, float]]:
        out = []
        for k in range(n + 1):
            t = k / n
            w = width * math.sin(math.pi * t ** 0.8) ** 0.6
            w *= 1 - depth * (1 - abs(math.sin(lobes * math.pi * t + phase)))
            out.append((w, base - length * t))
        return out

    pts = ([(cx - w, y) for w, y in half(0.0)]
           + [(cx + w, y) for w, y in reversed(half(math.pi / 2)[:-1])])
    return 'path d="M' + "L".join(f"{_coord(x)} {_coord(y)}" for x, y in pts) + 'z"'


SKETCHBOT_SVGS.update({
    "heart box of chocolates": _art(  # an open heart-shaped red box seen from above, chocolates in gold cups
        [("#d22f27", _t6_heart_wall(36, 6, 1, 6)), ("#ea5a47", _t6_heart(36, 6, 1)),
         ("#f1b31c", _t6_heart(36, 12, 0.8)),
         *((fill, f'circle cx="{x}" cy="{y}" r="5.5"') for fill, x, y in (
             ("#6a462f", 23, 24), ("#a57939", 49, 24), ("#a57939", 29, 37), ("#6a462f", 43, 37),
             ("#6a462f", 36, 48)))],
        '|'.join(f'path d="M{x - 3} {y}c1.5-1.5 2.5 1.5 4 0s1.5 1.5 2.5 0"' for x, y in ((23, 24), (49, 24), (29, 37),
                                                                                         (43, 37), (36, 48)))),
    "nest of spaghetti": _art(  # a nest of spaghetti in a shallow white bowl seen from above, sauce and basil on top
        [("#ffffff", 'ellipse cx="36" cy="34" rx="32" ry="22"'),
         ("#fcea2b", _frilled_ellipse(36, 34, 24, 16, 9, 0.07)),
         ("#d22f27", 'path d="M27 33c-1-3 2-5 4-5 1-2 5-2.5 7-1.5 3-1 7 1 7 3.5 2 1 1 4-1 4.5-1 2-4 2.5-6 1.5'
                     '-2 1-5 1-6-.5-3 0-5-1-5-2.5z"'),
         ("#5c9e31", 'path d="M40 29c2-7 10-10 17-9-2 7-10 10-17 9z"')],
        _t6_nest(36, 34, 12, 22, 1.9, 0.66) + '|path d="M40 29c6-2 12-5 17-9"|'
        'path d="M4 34c0 14 14.3 26 32 26s32-12 32-26"',
        fills=(("#d0cfce", 'path d="M4 34c0 14 14.3 26 32 26s32-12 32-26z"'),)),
    "salad in a wooden bowl": _art(  # a wooden bowl heaped with lettuce, tomato and cucumber, on a foot
        [("#6a462f", 'path d="M27 56h18l3 7H24z"'),
         ("#5c9e31", _t6_mound(36, 40, 28, 25, 7, 0.1)),
         ("#b1cc33", 'path d="M20 36c-2-7 3-13 9-13 0 6-4 11-9 13zM61 34c1-6-1-11-6-13-1 5 1 10 6 13z"'),
         ("#d22f27", 'circle cx="31" cy="32" r="5"'), ("#d22f27", 'circle cx="52" cy="36" r="4.5"'),
         ("#ffffff", 'circle cx="42" cy="25" r="4.5"'), ("#b1cc33", 'circle cx="42" cy="25" r="2.5"'),
         ("#ffffff", 'circle cx="19" cy="37.5" r="4"'), ("#b1cc33", 'circle cx="19" cy="37.5" r="2"'),
         ("#a57939", 'path d="M6 40h60c0 12-13 19-30 19S6 52 6 40z"')],
        'path d="M11 47c14 4 36 4 50 0"|path d="M31 29v6M28 32h6M52 33.5v5M49.5 36h5"|'
        'path d="M22 33l5-7M60 31l-4-8"|path d="M26 20c1-2 3-3 5-3.5"'),
    "slice of cherry pie": _art(  # a slice of pie seen from its side: a golden top, cherries in its cut face
        [("#f4aa41", 'path d="M6 48L66 34V50L6 64z"'),
         ("#d22f27", 'path d="M6 51L66 37V46L6 60z"'),
         ("#f1b31c", 'path d="M6 48L44 17C55 18 64 26 66 34z"'),
         ("#f4aa41", 'path d="M43 14C56 14 68 22 69 35C69 38 67 40 64 39C62 29 55 22 44 20C41 19 40 15 43 14z"')],
        'path d="M6 51L66 37M6 60L66 46"|'
        'path d="M30 37l6-4M42 33l6-4M38 26l5-3"|'
        + '|'.join(f'path d="M{x} {y}c-1.5 0-2.5-1-2.5-2s1-2 2.5-2 2.5 1 2.5 2-1 2-2.5 2z"' for x, y in
                   ((18, 55), (31, 52), (44, 49), (57, 46)))),
    "bowl of olives": _art(  # a little blue bowl heaped with green and black olives, two olive leaves tucked in
        [("#b1cc33", 'path d="M57 33c2-6 6-10 12-12-1 6-5 11-12 12z"'),
         ("#b1cc33", 'path d="M15 31C11 27 5 25 1 26c3 4 8 6 14 5z"'),
         *((fill, f'ellipse cx="{x}" cy="{y}" rx="6.5" ry="4.5" transform="rotate({r} {x} {y})"')
           for fill, x, y, r in (
               ("#3f3f3f", 15, 37.5, -25), ("#5c9e31", 28, 37.5, 10), ("#3f3f3f", 41, 37.5, -10),
               ("#5c9e31", 54, 37.5, 25), ("#5c9e31", 22, 27.5, 20), ("#3f3f3f", 35, 27.5, -5),
               ("#5c9e31", 48, 27.5, -20))),
         ("#61b2e4", 'path d="M6 42h60c0 12-13 20-30 20S6 54 6 42z"')],
        'path d="M12 48c14 4 34 4 48 0"|path d="M59 31c3-4 6-7 10-10M13 30C9 28 5 27 1 26"|'
        'path d="M12 35c1-1 2-1.5 3-1.5M38 35.5c1-1 2-1.5 3-1.5M32 25.5c1-1 2-1.5 3-1.5"'),
    "bottle of beer": _art(  # a brown bottle of beer, long in the neck: a gold cap and neck label, an oval label
        [("#6a462f", 'path d="M32 7h8v16c0 5 8 8 8 15v25c0 2-1 3-3 3H27c-2 0-3-1-3-3V38c0-7 8-10 8-15z"'),
         ("#f1b31c", 'path d="M32 14h8v8h-8z"'), ("#f1b31c", 'path d="M31 3h10v5H31z"'),
         ("#fcea2b", 'ellipse cx="36" cy="48" rx="9" ry="7"')],
        'path d="M31.5 46h9M33 50h6"|path d="M28 34c-1 1.5-1 3-1 5M27.5 58v3"'),
    # a salami lying with its cut end to the right, tied round with string, two slices in front, peppercorns in them;
    # its flecks of fat are colour alone, inside the outlines (white: the pen draws them as nothing)
    "salami": tuple(layer + extra for layer, extra in zip(_art(
        [("#d22f27", 'path d="M16 20H60V44H16C10 44 6 38 6 32S10 20 16 20z"'),
         ("#ea5a47", 'ellipse cx="60" cy="32" rx="5" ry="12"'),
         ("#ea5a47", 'ellipse cx="24" cy="55" rx="11" ry="7"'),
         ("#ea5a47", 'ellipse cx="49" cy="56" rx="11" ry="7"')],
        'path d="M6 32H2M3 28l3 4-3 4"|path d="M22 20c1.5 8 1.5 16 0 24M34 20c1.5 8 1.5 16 0 24'
        'M46 20c1.5 8 1.5 16 0 24"|'
        'path d="M24 55h0M50 56h0M18 59h0M31 58h0M43 53h0M55 59h0"'), (
        "".join(f'<circle cx="{x}" cy="{y}" r="1.2" fill="#ffffff"/>' for x, y in (
            (59, 26), (61, 33), (59, 38), (20, 52), (28, 54), (24, 59), (15, 55), (46, 56), (53, 53), (48, 60),
            (57, 56.5), (40, 57))), ""), strict=True)),
    "fallen log": _art(  # a log lying on its side: dark bark, its cut end to the left with rings, a broken stub
        [("#6a462f", 'path d="M50 34l4-12h6l-1 12z"'),
         ("#a57939", 'path d="M14 30H60c5 0 8 8 8 15s-3 15-8 15H14z"'),
         ("#f4aa41", 'ellipse cx="14" cy="45" rx="9" ry="15"'),
         ("#debb90", 'ellipse cx="54" cy="22" rx="3" ry="1.5"')],
        'ellipse cx="14" cy="45" rx="5" ry="9"|ellipse cx="14" cy="45" rx="1.5" ry="3"|'
        'path d="M28 37c8-1 14 1 22 0M30 52c8 1 16-1 24 0M40 44c6 0 10 1 16 0"'),
    "green oak leaf": _art(  # a green oak leaf on its stalk: rounded lobes, a midrib and a vein to each lobe
        [("#6a462f", 'path d="M35 58h2v9h-2z"'), ("#5c9e31", _t6_lobed_leaf(36, 60, 56, 22, 4, 0.55))],
        'path d="M36 59V12"|path d="M36 58l-11-5M36 44l-14-5M36 30l-12-5M36 51l12-5M36 37l13-5M36 23l9-5"'),
    # a long low hedge clipped round on top, in flower: its blossoms are colour alone, inside the outline
    "flowering hedge": tuple(layer + extra for layer, extra in zip(_art(
        [("#5c9e31", 'path d="M3 62V40C3 33 8 30 13 32C16 27 23 27 26 31C29 27 36 27 39 31C42 27 49 27 52 31'
                     'C55 27 62 28 64 33C68 33 69 37 69 40V62z"')],
        'path d="M3 62h66"|path d="M13 32c-1 2-1 4 0 6M26 31c-1 2-1 4 0 6M39 31c-1 2-1 4 0 6M52 31c-1 2-1 4 0 6"|'
        'path d="M10 46c2-1.5 4-1.5 6 0M30 52c2-1.5 4-1.5 6 0M50 45c2-1.5 4-1.5 6 0M20 57c2-1.5 4-1.5 6 0'
        'M44 57c2-1.5 4-1.5 6 0M60 54c2-1.5 4-1.5 6 0"'), (
        "".join(f'<circle cx="{x}" cy="{y}" r="1.4" fill="{fill}"/>' for fill, x, y in (
            ("#ffffff", 9, 37), ("#ffa7c0", 19, 33), ("#ffffff", 32, 34), ("#ffa7c0", 45, 33), ("#ffffff", 58, 34),
            ("#ffa7c0", 22, 42), ("#ffffff", 40, 42), ("#ffa7c0", 62, 41), ("#ffffff", 15, 52), ("#ffa7c0", 42, 49),
            ("#ffffff", 55, 51), ("#ffa7c0", 9, 58), ("#ffffff", 33, 59), ("#ffa7c0", 29, 45))), ""), strict=True)),
    "basket of fries": _art(  # french fries heaped in a red plastic basket, seen from the side
        [("#fcea2b", 'path d="M12 33l5-24 4 1-4 23zM20 33l2-26h4l-1 26zM28 33l1-24h4l-1 24zM36 33l3-27 4 .5-2 26.5z'
                     'M44 33l5-23 4 1-4 22zM51 33l7-19 3.5 1.5-6 17.5z"'),
         ("#d22f27", 'path d="M6 33h60l-5 28H11z"')],
        'path d="M14 40h44M15 47h42M16 54h40"|path d="M22 33v28M36 33v28M50 33v28"'),
    "peacock feather": _art(  # a peacock feather, on a slant: a bare quill, a green vane round a blue and gold eye
        [("#6a462f", 'path d="M35 51h2v17h-2z"'),
         ("#5c9e31", 'path d="M36 52C30 44 21 31 21 20C21 10 28 4 36 4S51 10 51 20C51 31 42 44 36 52z"'),
         ("#f1b31c", 'ellipse cx="36" cy="20" rx="10" ry="12"'), ("#61b2e4", 'ellipse cx="36" cy="21" rx="6.5" ry="8"'),
         ("#1e50a0", 'ellipse cx="36" cy="22" rx="3.5" ry="4.5"')],
        'path d="M36 32V51"|path d="M36 46l-4-4M36 46l4-4M36 39l-6-5M36 39l6-5"', transform="rotate(30 36 36)"),
    "green grapes": _art(  # a bunch of green grapes hanging from its stalk, a vine leaf beside it
        [("#6a462f", 'path d="M35 16l2-11h2.5l-2 11z"'),
         ("#5c9e31", 'path d="M35 12C28 4 18 2 9 6c4 7 13 10 26 6z"'),
         *(("#b1cc33", f'circle cx="{x}" cy="{y}" r="5.4"') for x, y in (
             (21, 21), (31, 21), (41, 21), (51, 21), (26, 30), (36, 30), (46, 30), (21, 39), (31, 39), (41, 39),
             (51, 39), (26, 48), (36, 48), (46, 48), (31, 57), (41, 57), (36, 66)))],
        'path d="M35 12C28 9 20 7 12 7"',
        # the shade between the grapes, through the outer grapes' middles: the bunch hides what is behind it
        fills=(("#5c9e31", 'path d="M21 21H51V39L46 48L41 57L36 66L31 57L26 48L21 39z"'),)),
    # a double cheeseburger: a sesame bun, lettuce, two patties each under a slice of cheese; the seeds are colour
    # alone, inside the bun's outline
    "double cheeseburger": tuple(layer + extra for layer, extra in zip(_art(
        [("#f4aa41", 'path d="M8 25C8 13 20 7 36 7S64 13 64 25z"'),
         ("#5c9e31", 'path d="M6 25h60v3l-4 3-4-3-4 3-4-3-4 3-4-3-4 3-4-3-4 3-4-3-4 3-4-3-4 3-4-3-4 3-4-3z"'),
         ("#6a462f", 'path d="M10 31h52c2 0 3 1.5 3 3.5S64 38 62 38H10c-2 0-3-1.5-3-3.5S8 31 10 31z"'),
         ("#fcea2b", 'path d="M5 38h62l-3 4H8z"'),
         ("#6a462f", 'path d="M10 42h52c2 0 3 2 3 4.5S64 51 62 51H10c-2 0-3-2-3-4.5S8 42 10 42z"'),
         ("#f4aa41", 'path d="M8 51h56v6c0 4-3 6-6 6H14c-3 0-6-2-6-6z"')]), (
        "".join(f'<ellipse cx="{x}" cy="{y}" rx="1.6" ry="1" fill="#ffffff"/>' for x, y in (
            (24, 15), (34, 12), (46, 14), (54, 19), (18, 21), (30, 19), (42, 20))), ""), strict=True)),
    "halved pear": _art(  # a pear cut in half from stalk to base: its white flesh, the core and two pips
        [("#6a462f", 'path d="M35 8.2V2h2.5v6.2z"'),
         ("#b1cc33", 'path d="M36 8C30 8 28 14 28 20C28 28 14 34 14 48C14 58 24 66 36 66S58 58 58 48C58 34 44 28 44 20'
                     'C44 14 42 8 36 8z"'),
         ("#fff6d5", 'path d="M36 11.5C32 11.5 31 15 31 21C31 29 17.5 35 17.5 48C17.5 56 26 62.5 36 62.5'
                     'S54.5 56 54.5 48C54.5 35 41 29 41 21C41 15 40 11.5 36 11.5z"'),
         ("#f1e0a8", 'ellipse cx="36" cy="46" rx="7.5" ry="9.5"'),
         ("#6a462f", 'path d="M36 38c-2 2-2.5 5-1.5 7 2-1 2.5-4 1.5-7z"'),
         ("#6a462f", 'path d="M36 47c2 2 2.5 5 1.5 7-2-1-2.5-4-1.5-7z"')],
        'path d="M36 14v22"'),
})


# --- third pictures, round thirds11 (issue 12: "a second and third picture for every label that has one", so that
# "replace the X" has something to switch to twice): another kind of each of these vehicles, places and things of
# the park, drawn for sketchbot in the house style (closed outlines over a solid silhouette, 72 x 72 like
# OpenMoji); vehicles in profile have their front where the label's others have it (FACING).
def _thirds11_band(w, y0: float, y1: float, lo, hi, n: int = 24) -> str:
    """The part of an outline of half-width w(y) about x = 36 between two edges across it, lo(x) above and hi(x)
    below (functions of x, for a zigzag band), from y0 to y1 where the edges meet the sides: a band of a balloon's
    envelope as one closed path whose sides lie on the envelope's outline (an element without paint)."""
    def side(sign: float, a: float, b: float) -> list[tuple[float, float]]:
        return [(36 + sign * w(a + (b - a) * k / n), a + (b - a) * k / n) for k in range(n + 1)]
    xl, xr = 36 - w(y0), 36 + w(y0)
    top = [(xl + (xr - xl) * k / n, lo(xl + (xr - xl) * k / n)) for k in range(n + 1)]
    xl1, xr1 = 36 - w(y1), 36 + w(y1)
    bottom = [(xr1 - (xr1 - xl1) * k / n, hi(xr1 - (xr1 - xl1) * k / n)) for k in range(n + 1)]
    pts = top + side(1, lo(xr), hi(xr1))[1:] + bottom[1:] + side(-1, hi(xl1), lo(xl))[1:]
    return 'path d="M' + "L".join(f"{_coord(x)} {_coord(y)}" for x, y in pts) + 'z"'


def _thirds11_envelope(y: float) -> float:
    """The half-width of the banded balloon's envelope at height y: a round crown down to y = 28, then a taper to
    its mouth at y = 52."""
    if y <= 28:
        return math.sqrt(max(0.0, 24.0 ** 2 - (y - 28) ** 2))
    t = (y - 28) / 24
    return 24 - 17 * (3 * t * t - 2 * t * t * t)


def _thirds11_zigzag(y: float, depth: float, teeth: int = 6):
    """An edge across the balloon at height y, zigzagging ``depth`` up and down, ``teeth`` points across."""
    def edge(x: float) -> float:
        u = ((x - 12) / 48 * teeth) % 1
        return y + depth * (abs(2 * u - 1) * 2 - 1)
    return edge


def _thirds11_spokes(cx: float, cy: float, r0: float, r1: float, n: int, phase: float = 0.0) -> str:
    """n spokes of a wheel from radius r0 to r1 about (cx, cy), as one path (an element without paint)."""
    return 'path d="' + "".join(
        f"M{_coord(cx + r0 * math.cos(t))} {_coord(cy + r0 * math.sin(t))}"
        f"L{_coord(cx + r1 * math.cos(t))} {_coord(cy + r1 * math.sin(t))}"
        for t in (phase + 2 * math.pi * k / n for k in range(n))) + '"'


def _thirds11_chute(x0: float, y0: float, x1: float, y1: float, waves: int, amp: float, depth: float,
                    n: int = 40) -> str:
    """A wavy slide's chute seen from the side: a band ``depth`` thick whose top runs from (x0, y0) down to (x1, y1)
    in ``waves`` humps of ``amp``, flat for its last tenth where one lands (an element without paint)."""
    top = []
    for k in range(n + 1):
        t = k / n
        x = x0 + (x1 - x0) * t
        s = min(t / 0.9, 1.0)
        top.append((x, y0 + (y1 - y0) * s - amp * math.sin(math.pi * waves * s) * (1 if s < 1 else 0)))
    pts = top + [(x, y + depth) for x, y in reversed(top)]
    return 'path d="M' + "L".join(f"{_coord(x)} {_coord(y)}" for x, y in pts) + 'z"'


SKETCHBOT_SVGS.update({
    "container ship": _art(  # a container ship, bow on the left: a blue hull over a red boot-topping, two stacks
        # of coloured containers on the deck, the white bridge and the funnel at the stern
        [("#3f3f3f", 'path d="M55 9H62V13H55z"'), ("#d22f27", 'path d="M55 13H62V22H55z"'),
         ("#ffffff", 'path d="M50 22H66V38H50z"'), ("#92d3f5", 'path d="M52 25H64V29H52z"'),
         *((c, f'path d="M{x} {y}h12v7h-12z"') for c, x, y in (
             ("#e27022", 18, 31), ("#5c9e31", 30, 31), ("#1e50a0", 18, 24), ("#f1b31c", 30, 24))),
         ("#d22f27", 'path d="M42 31h7v7h-7z"'),
         ("#1e50a0", 'path d="M2 38H68V52H11z"'), ("#d22f27", 'path d="M8.9 48H68V52H11z"')],
        'path d="M56 33H62V38"'),
    "patrol car": _art(  # a black and white patrol car, front on the left: black bonnet and boot, white doors
        # and roof, a red and blue light bar, a gold star on the front door
        [("#d22f27", 'path d="M30 21H37.5V25H30z"'), ("#1e50a0", 'path d="M37.5 21H45V25H37.5z"'),
         ("#ffffff", 'path d="M3 50V41C3 38 5 36 8 36H18L25 27C26 25.5 27.5 25 29 25H46C48 25 49 25.5 50 27L56 36H64'
                     'C66.5 36 68 38 68 41V50H64.5A7.5 7.5 0 0 0 49.5 50H22.5A7.5 7.5 0 0 0 7.5 50z"'),
         ("#3f3f3f", 'path d="M3 50V41C3 38 5 36 8 36H23V50H22.5A7.5 7.5 0 0 0 7.5 50z"'),
         ("#3f3f3f", 'path d="M49 36H64C66.5 36 68 38 68 41V50H64.5A7.5 7.5 0 0 0 49.5 50H49z"'),
         ("#92d3f5", 'path d="M28 28H37V35H21z"'), ("#92d3f5", 'path d="M40 28H47.5L52.5 35H40z"'),
         ("#f1b31c", 'path d="M31 38.5L32.2 41.3L35.2 41.5L32.9 43.4L33.6 46.3L31 44.7L28.4 46.3L29.1 43.4L26.8 41.5'
                     'L29.8 41.3z"'),
         ("#3f3f3f", 'circle cx="15" cy="50" r="6.5"'), ("#d0cfce", 'circle cx="15" cy="50" r="2.5"'),
         ("#3f3f3f", 'circle cx="57" cy="50" r="6.5"'), ("#d0cfce", 'circle cx="57" cy="50" r="2.5"')],
        'path d="M38.5 36V50"'),
    "vespa scooter": _art(  # a classic Italian motor scooter, front on the left: a rounded light blue body, a leg
        # shield, a round headlamp on the handlebars, a brown saddle, small wheels under rounded fenders
        # (each part ends where the next begins: the pen draws no hidden edge)
        [("#3f3f3f", 'circle cx="14" cy="55" r="7"'), ("#d0cfce", 'circle cx="14" cy="55" r="2.5"'),
         ("#3f3f3f", 'circle cx="53" cy="55" r="7"'), ("#d0cfce", 'circle cx="53" cy="55" r="2.5"'),
         ("#61b2e4", 'path d="M25.5 50H33.5V55H25.5z"'),
         ("#61b2e4", 'path d="M33 55C33 43 40 37 50 37C58 37 64 42 64 49V55H61A8 8 0 0 0 45 55z"'),
         ("#61b2e4", 'path d="M2.5 55A11.5 11.5 0 0 1 25.5 55H22A8 8 0 0 0 6 55z"'),
         ("#61b2e4", 'path d="M18.5 44.4L22 22H28L25.5 50A11.5 11.5 0 0 0 18.5 44.4z"'),
         ("#3f3f3f", 'path d="M15 19H31V22H15z"'), ("#fcea2b", 'circle cx="23" cy="15.5" r="3.5"'),
         ("#6a462f", 'path d="M39 37C39 34 41 32 44 32H58C60 32 61 33 61 35V37z"')],
        'path d="M46 44C52 44 57 46 59 50"'),
    "jogging stroller": _art(  # a three-wheeled jogging pushchair, front on the left: a big front wheel on a long
        # fork, an orange hood over a dark seat, the push handle up on the right, a big rear wheel
        [("#3f3f3f", 'circle cx="52" cy="56" r="9"'), ("#d0cfce", 'circle cx="52" cy="56" r="3"'),
         ("#3f3f3f", 'circle cx="14" cy="57" r="8"'), ("#d0cfce", 'circle cx="14" cy="57" r="2.5"'),
         ("#9b9b9a", _limb([(14, 57), (29.8, 46.6)], 3.0)),
         ("#9b9b9a", _limb([(47.8, 29.5), (60, 11)], 3.0)), ("#3f3f3f", _limb([(56, 10), (67, 10)], 4.0)),
         ("#3f3f3f", 'path d="M25 31H46L51 46H31z"'),
         ("#e27022", 'path d="M22 32C22 21 30 13 43 13L47 32z"')],
        'path d="M52 56L47.5 47"'),
    "banded balloon": _art(  # a hot air balloon in blue with a white and a yellow zigzag band round it, a red skirt
        # down to a wicker basket
        [("#6a462f", 'path d="M30 57H42V66H30z"'), ("#d22f27", 'path d="M29 51H43L41 57H31z"'),
         ("#1e50a0", _thirds11_band(_thirds11_envelope, 4, 52, lambda x: 4 - 0 * x, lambda x: 52 - 0 * x, n=40)),
         ("#ffffff", _thirds11_band(_thirds11_envelope, 17, 23, _thirds11_zigzag(17, 2.5), _thirds11_zigzag(23, 2.5))),
         ("#fcea2b", _thirds11_band(_thirds11_envelope, 30, 36, _thirds11_zigzag(30, 2.5), _thirds11_zigzag(36, 2.5)))],
        'path d="M30 61.5H42"'),
    "seaside hotel": _art(  # a pink seaside hotel: a yellow HOTEL sign on its roof, rows of windows over white
        # balconies, a red canopy over its glass door
        [("#3f3f3f", 'path d="M22 15H25V19H22zM47 15H50V19H47z"'),
         ("#fcea2b", 'path d="M17 3H55V15H17z"'),
         ("#ffb3c1", 'path d="M8 19H64V66H8z"'),
         *(("#92d3f5", f'path d="M{x} {y}h7v7h-7z"') for x in (13, 25, 40, 52) for y in (23, 36)),
         *(("#ffffff", f'path d="M{x - 1} {y + 7}h9v3h-9z"') for x in (13, 25, 40, 52) for y in (23, 36)),
         ("#92d3f5", 'path d="M29 53H43V66H29z"'), ("#d22f27", 'path d="M24 49H48L51 54H21z"'),
         ("#92d3f5", 'path d="M12 53H20V60H12zM52 53H60V60H52z"')],
        'path d="M20 6.5V11.5M24 6.5V11.5M20 9H24"|path d="M27 6.5H31V11.5H27z"|path d="M34 6.5H38M36 6.5V11.5"|'
        'path d="M45 6.5H41V11.5H45M41 9H44"|path d="M48 6.5V11.5H52"|path d="M36 54V66"'),
    "road tunnel": _art(  # a road tunnel: a concrete portal set in a green hillside, the road running into the
        # dark mouth with its centre line, a row of yellow lights over the mouth
        # (the hillside is drawn round the portal, not behind it: the pen draws no hidden edge)
        [("#5c9e31", 'path d="M2 56C4 32 18 14 36 14S68 32 70 56H60V21H12V56z"'),
         ("#d0cfce", 'path d="M12 21H60V56H12z"'),
         ("#3f3f3f", 'path d="M21 56V40C21 33 27 30 36 30S51 33 51 40V56z"'),
         ("#9b9b9a", 'path d="M3 68L21 56H51L69 68z"'),
         *(("#fcea2b", f'circle cx="{x}" cy="25.5" r="1.8"') for x in (20, 28, 36, 44, 52))],
        'path d="M36 58V60.5M36 63.5V67"'),
    "wooden bus shelter": _art(  # a country bus shelter: a wooden shed, open at the front, under a pitched red roof,
        # a bench inside, a round bus stop sign on a post at its side
        [("#6a462f", 'path d="M4 30H48V64H4z"'), ("#3f3f3f", 'path d="M9 34H43V64H9z"'),
         ("#a57939", 'path d="M11 48H41V52H11z"'), ("#a57939", 'path d="M13 52H16V58H13zM36 52H39V58H36z"'),
         ("#d22f27", 'path d="M1 31L12 16H40L51 31z"'),
         ("#9b9b9a", 'path d="M57 26H60V66H57z"'), ("#fcea2b", 'circle cx="58.5" cy="18" r="9"'),
         ("#5c9e31", 'circle cx="58.5" cy="18" r="5.5"')],
        'path d="M56.5 15V21M60.5 15V21M56.5 18H60.5"|path d="M2 64H70"'),
    "wooden wheelbarrow": _art(  # a wooden wheelbarrow heaped with green garden cuttings: a plank tray, a spoked
        # wooden wheel in front on the right, the handles behind on the left, a leg
        # (each part ends where the next begins: the pen draws no hidden edge)
        [("#6a462f", 'path d="M4.84 25.47L14.35 30.7L17.1 36.2L3.16 28.53A1.75 1.75 0 0 1 4.84 25.47z"'),
         ("#6a462f", 'path d="M22 46H25.5L24.5 59H21.5z"'), ("#6a462f", 'path d="M46.5 46H51L53.6 48.6L51 51z"'),
         ("#a57939", 'circle cx="58" cy="55" r="8"'), ("#6a462f", 'circle cx="58" cy="55" r="2.5"'),
         ("#5c9e31", _t6_mound(37, 26, 23, 10, 5, 0.12)),
         ("#a57939", 'path d="M12 26H62L54 46H22z"')],
        'path d="M15.5 33H59.2M18.75 39.5H56.6"|' + _thirds11_spokes(58, 55, 2.5, 6.5, 6, 0.3)),
    "wavy slide": _art(  # a playground tower slide: a wooden tower under a red roof, a ladder up its side, a
        # yellow wavy chute down to the right
        [("#d22f27", 'path d="M4 16L16 4L28 16z"'),
         ("#a57939", 'path d="M7 16H10V30H7zM22 16H25V30H22z"'),
         ("#a57939", 'path d="M5 30H27V64H5z"'),
         ("#f1b31c", _thirds11_chute(27, 30, 68, 60, 2, 4, 5))],
        'path d="M10 36H22M10 43H22M10 50H22M10 57H22"|path d="M10 36V64M22 36V64"'),
    "tyre sandbox": _art(  # a sandpit in a big tractor tyre seen from above the front, full of sand, a red bucket
        # and a blue spade in it
        [("#3f3f3f", 'ellipse cx="36" cy="47" rx="32" ry="16"'),
         ("#f1b31c", 'ellipse cx="36" cy="45" rx="23" ry="9"'),
         ("#d22f27", 'path d="M22 40H33L31.5 50H23.5z"'),
         ("#a57939", _limb([(38, 49.5), (47.8, 44.3)], 2.5)),
         ("#1e50a0", 'path d="M46.5 41.5L52 39.5L55 44.5L49.5 47z"')],
        'path d="M22 40C22 36 33 36 33 40"|path d="M10 52L13 55M19 57L21 60.5M29 59L30 62M43 59L42 62M53 57L51 60.5'
        'M62 52L59 55"'),
    "half pipe": _art(  # a skateboard half pipe from the side: two curved walls, a steel deck on both tops, a
        # wooden frame under them
        [("#a57939", 'path d="M4 64V22H12C12 46 20 58 32 58H40C52 58 60 46 60 22H68V64z"'),
         ("#9b9b9a", 'path d="M2 19H12V22H2zM60 19H70V22H60z"')],
        'path d="M8 22V64M64 22V64"|path d="M8 40L14 46M64 40L58 46"|path d="M2 64H70"'),
    "extension ladder": _art(  # an aluminium extension ladder standing upright: its fly section in front of the
        # base section and pulled up out of it, rungs in line, black rubber feet
        [*(("#d0cfce", f'path d="M{x} 28H{x + 5}V63H{x}z"') for x in (15, 52)),
         *(("#3f3f3f", f'path d="M{x} 63H{x + 7}V68H{x}z"') for x in (14, 51)),
         *(("#9b9b9a", f'path d="M20 {y}H52V{y + 3.5}H20z"') for y in (51, 58)),
         *(("#d0cfce", f'path d="M{x} 3H{x + 5}V47H{x}z"') for x in (21, 46)),
         *(("#9b9b9a", f'path d="M26 {y}H46V{y + 3.5}H26z"') for y in (9, 17, 25, 33, 41))]),
    "cone hurdle": _art(  # a training hurdle: a red and white pole across two yellow cones (each cone drawn above
        # and below the pole in front of it: the pen draws no hidden edge)
        [*(("#fcea2b", f'path d="M{c} 18L{c + 4} 34H{c - 4}z"') for c in (16, 56)),
         *(("#fcea2b", f'path d="M{c - 5} 38H{c + 5}L{c + 10} 58H{c + 12}V62H{c - 12}V58H{c - 10}z"')
           for c in (16, 56)),
         *((("#d22f27" if k % 2 == 0 else "#ffffff"), f'path d="M{8 + 8 * k} 34H{16 + 8 * k}V38H{8 + 8 * k}z"')
           for k in range(7))]),
    "reel mower": _art(  # a push reel mower seen from the front on the left: the near wheel, the cylinder of
        # curved blades running back to the far wheel, a wooden handle up to the left with a T grip (the far wheel
        # and the cylinder are fills: the pen draws only the edges that show)
        [("#3f3f3f", 'circle cx="20" cy="52" r="11"'), ("#5c9e31", 'circle cx="20" cy="52" r="3.5"'),
         ("#6a462f", _limb([(32.63, 40.49), (9.2, 11.5)], 3.0)),
         ("#3f3f3f", _limb([(2.6, 14.44), (13.4, 5.56)], 3.5))],
        'path d="M40.34 37.4A10 10 0 1 1 44.8 48.54"|path d="M26.33 43L47.77 34.43A6 6 0 0 1 52.23 45.57L30.79 54.15"|'
        + "|".join(f'path d="M{_coord(20 + t * 0.9285 - 2.228)} {_coord(52 - t * 0.3714 - 5.571)}'
                   f'L{_coord(20 + (t - 4) * 0.9285 + 2.228)} {_coord(52 - (t - 4) * 0.3714 + 5.571)}"'
                   for t in (14, 18.5, 23, 27.5)),
        fills=(("#3f3f3f", 'circle cx="50" cy="40" r="10"'),
               ("#d0cfce", 'path d="M17.77 46.43L47.77 34.43A6 6 0 0 1 52.23 45.57L22.23 57.57A6 6 0 0 1 17.77 '
                           '46.43z"'))),
    "wheelchair from the front": _art(  # a manual wheelchair seen from the front: its two big wheels leaning in at
        # the top, a blue sling seat and back between the frame's push handles, footplates and casters
        [*(("#3f3f3f", f'ellipse cx="{x}" cy="46.5" rx="3.5" ry="20.5" transform="rotate({a} {x} 46.5)"')
           for x, a in ((12.5, 5), (59.5, -5))),
         *(("#9b9b9a", f'path d="M{x} 12H{x + 3}V58H{x}z"') for x in (17.5, 51.5)),
         *(("#3f3f3f", f'path d="M{x} 7H{x + 4}V12H{x}z"') for x in (17, 51)),
         ("#1e50a0", 'path d="M20.5 14H51.5V36H20.5z"'), ("#61b2e4", 'path d="M20.5 36H51.5V44H20.5z"'),
         *(("#9b9b9a", f'path d="M{x} 44H{x + 3}V58H{x}z"') for x in (26, 43)),
         *(("#3f3f3f", f'path d="M{x} 58H{x + 12}V62H{x}z"') for x in (20.5, 39.5)),
         *(("#3f3f3f", f'path d="M{x} 62H{x + 4}V67H{x}z"') for x in (17, 51))]),
})


# --- third pictures of things, places and food that had two (group 4 of the thirds: window, box, house, door,
# mountain, lamp, bucket, ...; issue 12: "replace the X" twice shows a third picture), drawn for sketchbot.
SKETCHBOT_SVGS.update({
    "shuttered window": _art(  # an arched window with green shutters opened out to the sides, over a sill
        [("#5c9e31", 'rect x="6" y="20" width="14" height="38"'),
         ("#5c9e31", 'rect x="52" y="20" width="14" height="38"'),
         ("#ffffff", 'path d="M20 58V30a16 16 0 0 1 32 0v28z"'),
         ("#92d3f5", 'path d="M24 55V30a12 12 0 0 1 24 0v25z"'),
         ("#d0cfce", 'path d="M16 58h40v5H16z"')],
        'path d="M36 18v37M24 36h24"|path d="M9 27h8M9 33h8M9 39h8M9 45h8M9 51h8"|'
        'path d="M55 27h8M55 33h8M55 39h8M55 45h8M55 51h8"'),
    "open box": _art(  # an open cardboard box seen from the front, its four flaps folded up and out
        [("#f4aa41", 'path d="M19 26L23 10H49L53 26z"'),
         ("#6a462f", 'path d="M14 32L19 26H53L58 32z"'),
         ("#f4aa41", 'path d="M14 32L3 20L10 15L19 26z"'), ("#f4aa41", 'path d="M58 32L69 20L62 15L53 26z"'),
         ("#a57939", 'rect x="14" y="32" width="44" height="30"')],
        'path d="M30 32v8"'),
    "two-storey house": _art(  # a yellow house of two floors under a brown roof, a chimney, a door and four windows
        [("#d22f27", 'path d="M48 17.43V9H54V22.14z"'),
         ("#fcea2b", 'rect x="14" y="29" width="44" height="35"'),
         ("#6a462f", 'path d="M8 30L36 8L64 30z"'),
         ("#92d3f5", 'rect x="19" y="35" width="11" height="9"'),
         ("#92d3f5", 'rect x="42" y="35" width="11" height="9"'),
         ("#92d3f5", 'rect x="19" y="49" width="11" height="9"'),
         ("#a57939", 'rect x="42" y="48" width="11" height="16"')],
        'path d="M24.5 35v9M47.5 35v9M24.5 49v9"|path d="M50 56.5h0"'),
    "open door": _art(  # a red door swung open towards the viewer, the lit room showing through its frame
        [("#a57939", 'rect x="14" y="4" width="44" height="60"'),
         ("#fcea2b", 'rect x="19" y="9" width="34" height="55"'),
         ("#d22f27", 'path d="M19 9L34 5V67L19 64z"')],
        'path d="M30.5 38h0"'),
    "desk lamp": _art(  # an angled desk lamp: a round foot, two jointed arms and a red shade lit underneath
        [("#3f3f3f", 'path d="M18 64c0-4 6-6 12-6s12 2 12 6z"'),
         ("#9b9b9a", _limb([(30, 58), (20, 36), (40, 16)], 3)),
         ("#d22f27", 'path d="M38 19L43 14L65 27L51 41z"'),
         ("#fcea2b", 'ellipse cx="58" cy="34" rx="10" ry="3" transform="rotate(-45 58 34)"')],
        'circle cx="20" cy="36" r="1.5"'),
    "round tray": _art(  # a round silver tray seen from the front and above: its rim and its floor
        [("#9b9b9a", 'path d="M4 44v4c0 7 14 12 32 12s32-5 32-12v-4a32 12 0 0 1-64 0z"'),
         ("#d0cfce", 'ellipse cx="36" cy="44" rx="32" ry="12"'),
         ("#ffffff", 'ellipse cx="36" cy="44.5" rx="26" ry="8.5"')]),
    "halved red onion": _art(  # a red onion cut in half, its white rings ringed in purple, a sprout and roots
        [("#8967aa", 'path d="M36 10C32 20 12 26 12 42C12 54 23 63 36 63C49 63 60 54 60 42C60 26 40 20 36 10z"'),
         ("#f4e6f4", 'path d="M36 15C32 24 16 29 16 42C16 52 25 59 36 59C47 59 56 52 56 42C56 29 40 24 36 15z"')],
        'path d="M36 23C33 29 21 33 21 43C21 50 28 55 36 55C44 55 51 50 51 43C51 33 39 29 36 23z"|'
        'path d="M36 31C34 35 26 38 26 44C26 48 31 51 36 51C41 51 46 48 46 44C46 38 38 35 36 31z"|'
        'path d="M36 39C35 41 31 43 31 45C31 46.6 33.5 47.5 36 47.5C38.5 47.5 41 46.6 41 45C41 43 37 41 36 39z"|'
        'path d="M36 10V5"|path d="M32 63l-2 4M36 63v5M40 63l2 4"'),
    "black cab": _art(  # a London black cab in profile, front on the left: a tall cabin, a yellow TAXI light
        [("#fcea2b", 'rect x="35" y="15" width="10" height="4"'),
         ("#3f3f3f", 'path d="M6 50V41C6 38 8 36 12 36H18L22 22C22.5 20 24 19 26 19H54C57 19 59 21 60 24L63 36C66 37 '
                     '67 39 67 42V50C67 52 66 53 64 53H8C7 53 6 52 6 50z"'),
         ("#92d3f5", 'rect x="24" y="23" width="12" height="11"'),
         ("#92d3f5", 'rect x="39" y="23" width="16" height="11"'),
         ("#fcea2b", 'circle cx="9.5" cy="41" r="1.6"'),
         ("#3f3f3f", 'circle cx="17" cy="53" r="6"'), ("#3f3f3f", 'circle cx="55" cy="53" r="6"'),
         ("#9b9b9a", 'circle cx="17" cy="53" r="2.5"'), ("#9b9b9a", 'circle cx="55" cy="53" r="2.5"')],
        'path d="M37.5 36v11M41 39h2"'),
    "wooden bucket": _art(  # a wooden bucket of staves held by two iron hoops, a rope handle
        [("#a57939", 'path d="M14 28a22 4 0 0 0 44 0l-5 34H19z"'),
         ("#6a462f", 'ellipse cx="36" cy="28" rx="22" ry="4"'),
         ("#9b9b9a", 'path d="M15 34.5h42l-.6 4H15.6z"'), ("#9b9b9a", 'path d="M17.3 51h37.4l-.6 4H17.9z"')],
        'path d="M15 28C15 4 57 4 57 28"|path d="M25 32.5v29M36 32.5v29.5M47 32.5v29"'),
    "standing toothpaste tube": _art(  # a tube of toothpaste standing on its red cap, crimped at the top
        [("#d22f27", 'rect x="28" y="54" width="16" height="10" rx="1"'),
         ("#ffffff", 'path d="M26 54L24 14H48L46 54z"'), ("#5c9e31", 'path d="M25 34H47L46.6 42H25.4z"'),
         ("#d0cfce", 'rect x="23" y="8" width="26" height="6"')],
        'path d="M28 9v4M32 9v4M36 9v4M40 9v4M44 9v4"'),
    "blossom branch": _art(  # a branch of cherry blossom: a brown bough forking into twigs, pink flowers
        [("#6a462f", _limb([(4, 58), (30, 44), (66, 22)], 5.5)), ("#6a462f", _limb([(30, 44), (38, 24)], 3.5)),
         ("#6a462f", _limb([(48, 33), (58, 44)], 3.5)),
         ("#ffa7c0", _frilled_ellipse(38, 22, 5.5, 5.5, 5, 0.35)),
         ("#ffa7c0", _frilled_ellipse(59, 45, 5.5, 5.5, 5, 0.35)),
         ("#ffa7c0", _frilled_ellipse(64, 17, 5, 5, 5, 0.35)), ("#ffa7c0", _frilled_ellipse(20, 48, 5, 5, 5, 0.35)),
         ("#ffa7c0", _frilled_ellipse(46, 36, 4.5, 4.5, 5, 0.35)),
         ("#fcea2b", 'circle cx="38" cy="22" r="1.6"'), ("#fcea2b", 'circle cx="59" cy="45" r="1.6"'),
         ("#fcea2b", 'circle cx="64" cy="17" r="1.5"'), ("#fcea2b", 'circle cx="20" cy="48" r="1.5"'),
         ("#fcea2b", 'circle cx="46" cy="36" r="1.4"')]),
    "tyre swing": _art(  # a tyre hung on a rope from the bough of a tree
        [("#a57939", 'path d="M6 64V6H14V64z"'), ("#a57939", 'path d="M14 10.5L66 8a2.5 2.5 0 0 1 0 5L14 15.5z"'),
         ("#a57939", _limb([(44, 13), (44, 37)], 1.8)),
         ("#3f3f3f", 'path fill-rule="evenodd" d="M32 48a12 12 0 1 0 24 0a12 12 0 1 0-24 0zM38.5 48a5.5 5.5 0 1 0 11 '
                     '0a5.5 5.5 0 1 0-11 0z"')]),
    "front rabbit": _art(  # a brown rabbit sitting, seen from the front: long ears up, a white muzzle and belly
        [("#a57939", 'ellipse cx="30" cy="13" rx="3.8" ry="10"'),
         ("#a57939", 'ellipse cx="42" cy="13" rx="3.8" ry="10"'),
         ("#ffa7c0", 'ellipse cx="30" cy="14" rx="1.5" ry="6.5"'),
         ("#ffa7c0", 'ellipse cx="42" cy="14" rx="1.5" ry="6.5"'),
         ("#a57939", 'ellipse cx="36" cy="50" rx="15" ry="13"'),
         ("#ffffff", 'ellipse cx="36" cy="52" rx="8" ry="9"'),
         ("#a57939", 'ellipse cx="27" cy="62" rx="7" ry="3"'), ("#a57939", 'ellipse cx="45" cy="62" rx="7" ry="3"'),
         ("#a57939", 'circle cx="36" cy="30" r="11"'), ("#ffffff", 'ellipse cx="36" cy="35" rx="5" ry="3.5"')],
        'path d="M31.5 28h0M40.5 28h0"|path d="M36 33v2"|path d="M32 53v8M40 53v8"'),
    "halved boiled egg": _art(  # a hard-boiled egg cut in half lengthways: the white round a yellow yolk
        [("#ffffff", 'path d="M8 42C8 30 20 24 36 24C54 24 66 32 66 42C66 52 54 60 36 60C20 60 8 54 8 42z"'),
         ("#f1b31c", 'ellipse cx="32" cy="42" rx="12" ry="10"')]),
    "tossed pancake": _art(  # a pancake tossed up out of its frying pan, turning over in the air
        [("#3f3f3f", _limb([(50, 54), (68, 47)], 4.5)),
         ("#3f3f3f", 'path d="M4 55v3a24 8 0 0 0 48 0v-3a24 8 0 0 1-48 0z"'),
         ("#3f3f3f", 'ellipse cx="28" cy="55" rx="24" ry="8"'), ("#9b9b9a", 'ellipse cx="28" cy="55" rx="20" ry="5.5"'),
         ("#e27022", 'path d="M12 26a18 7 -15 0 1 35-9l.6 3.5a18 7 -15 0 1-35 9z"'),
         ("#f4aa41", 'ellipse cx="29.5" cy="21.5" rx="18" ry="7" transform="rotate(-15 29.5 21.5)"')],
        'path d="M24 20h0M33 19h0M29 24h0"'),
    "earthenware jug": _art(  # a brown earthenware jug with a pouring lip, a handle and a blue glazed band
        [("#a57939", _limb([(46, 22), (59, 25), (60, 36), (52, 46)], 4.5)),
         ("#a57939", 'path d="M24 12H46L45 20C55 26 58 40 54 52C52 58 48 62 44 62H28C24 62 20 58 18 52C14 40 17 26 '
                     '25 20L18 11z"'),
         ("#61b2e4", 'path d="M16.3 36H55.7L55.6 42H16.4z"')],
        'path d="M25 20H45"'),
    "leaning palm tree": _art(  # a palm tree leaning over a sandy island, coconuts under its fronds
        [("#f1b31c", 'path d="M4 64C10 55 28 52 40 53C54 54 64 58 68 64z"'),
         ("#a57939", _limb(_bezier((30, 56), (30, 42), (38, 28), (50, 18)), 5)),
         ("#5c9e31", 'path d="M50 18C40 8 26 8 18 18C30 14 40 15 50 18z"'),
         ("#5c9e31", 'path d="M50 18C46 8 38 4 30 4C38 8 44 12 50 18z"'),
         ("#5c9e31", 'path d="M50 18C56 8 64 6 70 10C62 10 56 14 50 18z"'),
         ("#5c9e31", 'path d="M50 18C60 16 68 22 68 32C64 26 58 22 50 18z"'),
         ("#5c9e31", 'path d="M50 18C44 22 38 30 38 38C42 30 46 24 50 18z"'),
         ("#6a462f", 'circle cx="48" cy="22" r="2.6"'), ("#6a462f", 'circle cx="53" cy="21.5" r="2.6"')],
        'path d="M32 48h4M34 40h4M38 32h4"'),
    "soda can": _art(  # a red can of soda standing, a white wave round it, its silver top and foot
        [("#d22f27", 'rect x="22" y="12" width="28" height="48"'),
         ("#d0cfce", 'path d="M22 12L25 8H47L50 12z"'), ("#d0cfce", 'path d="M22 60H50L47 64H25z"'),
         ("#ffffff", 'path d="M22 34C30 28 42 42 50 34V40C42 48 30 34 22 40z"')],
        'path d="M33 10h6"'),
})


# Third pictures, round thirds7 (issue 12: "replace the X" twice shows three different pictures): another kind
# or view of each label that had two, drawn for sketchbot in the house style (closed outlines over a solid
# silhouette, 72 x 72 like OpenMoji); vehicles in profile front on the left, as the label's others.
def _t7_spokes(cx: float, cy: float, r0: float, r1: float, n: int, phase: float = 0.0) -> str:
    """n spokes of a wheel from radius r0 to r1 about (cx, cy), as one path (an element without paint)."""
    d = []
    for k in range(n):
        t = phase + 2 * math.pi * k / n
        d.append(f"M{_coord(cx + r0 * math.cos(t))} {_coord(cy + r0 * math.sin(t))}"
                 f"L{_coord(cx + r1 * math.cos(t))} {_coord(cy + r1 * math.sin(t))}")
    return 'path d="' + "".join(d) + '"'


def _t7_ray(cx: float, cy: float, r0: float, r1: float, w: float, t: float) -> str:
    """A sun's ray: a capsule ``w`` wide from radius r0 to r1 about (cx, cy) at angle t (an element without paint)."""
    ux, uy = math.cos(t), math.sin(t)
    nx, ny = -uy * w / 2, ux * w / 2
    (x0, y0), (x1, y1) = (cx + r0 * ux, cy + r0 * uy), (cx + r1 * ux, cy + r1 * uy)
    r = _coord(w / 2)
    return (f'path d="M{_coord(x0 + nx)} {_coord(y0 + ny)}L{_coord(x1 + nx)} {_coord(y1 + ny)}A{r} {r} 0 0 0 '
            f'{_coord(x1 - nx)} {_coord(y1 - ny)}L{_coord(x0 - nx)} {_coord(y0 - ny)}A{r} {r} 0 0 0 '
            f'{_coord(x0 + nx)} {_coord(y0 + ny)}z"')


SKETCHBOT_SVGS.update({
    "barrel wave": _art(  # a wave seen from the side as it tubes: its lip thrown forward over the dark hollow,
        # landing in foam (the body and the hollow are fills: the foam hides the lip's underside)
        [("#ffffff", 'path d="M4 62C2 56 4 50 9 47C11 43 17 42 20 45C24 42 30 44 31 49C35 49 38 53 37 57C40 58 41 60 '
                     '41 62z"')],
        'path d="M9 46C7 42 7 37 9 32C15 17 28 8 42 8C56 8 68 18 70 34V62"|path d="M19.5 44.5C19 33 27 23 39 23'
        'C49 23 55 31 55 41C55 50 50 56 42 58"|path d="M42 14C53 14 62 21 65 32"|path d="M2 62h68"',
        fills=(("#61b2e4", 'path d="M70 62V34C68 18 56 8 42 8C28 8 15 17 9 32C7 37 7 42 9 46L18 44C18 33 27 23 39 23'
                           'C49 23 55 31 55 41C55 50 50 56 42 58L40 62z"'),
               ("#1e50a0", 'path d="M18 44C18 33 27 23 39 23C49 23 55 31 55 41C55 50 50 56 42 58L40 62H20z"'))),
    "golden coach": _art(  # a gilded state coach: a round gold body under a crown, a window, red wheels, shafts left
        [("#6a462f", 'path d="M14 41.5L2 37.5V40.5L14 44.5z"'), ("#d22f27", 'path d="M9 29H22V40H14V38.5H10z"'),
         ("#f1b31c", 'path d="M24 40C22 26 30 14 43 14S64 26 62 40z"'),
         ("#f1b31c", 'path d="M37 14L36 7L40 10L43 5L46 10L50 7L49 14z"'),
         ("#92d3f5", 'path d="M35 22H51V33H35z"'),
         ("#6a462f", 'path d="M14 40H64V44H14z"'),
         ("#d22f27", 'circle cx="51" cy="55" r="11"'), ("#f1b31c", 'circle cx="51" cy="55" r="2.5"'),
         ("#d22f27", 'circle cx="21" cy="58" r="8"'), ("#f1b31c", 'circle cx="21" cy="58" r="2"')],
        _t7_spokes(51, 55, 2.5, 9, 6, 0.52) + '|' + _t7_spokes(21, 58, 2, 6, 4, 0.79)),
    "summer sun": _art(  # a hot summer sun: an orange disc in a ring of rounded yellow rays, long and short by turns
        [*(("#f1b31c", _t7_ray(36, 36, 21, 33 if k % 2 == 0 else 28.5, 6, 2 * math.pi * k / 16 - math.pi / 2))
           for k in range(16)),
         ("#e27022", 'circle cx="36" cy="36" r="18"')]),
    "vintage fire engine": _art(  # an old fire engine from the side: a long bonnet on the left,
        # a rounded cab with its window, a ladder along the top, a hose reel, spoked wheels
        [("#d0cfce", 'path d="M24 14H68V19H24z"'), ("#3f3f3f", 'path d="M60 19H63V32H60z"'),
         ("#d22f27", 'path d="M4 46V35C4 33 5 32 7 32H22V23C22 20 24 19 27 19H32C35 19 36 20 37 23L39 32H68V46z"'),
         ("#92d3f5", 'path d="M26 23H33L35 31H26z"'),
         ("#9b9b9a", 'circle cx="53" cy="37" r="6"'),
         ("#3f3f3f", 'circle cx="16" cy="54" r="8"'), ("#d0cfce", 'circle cx="16" cy="54" r="3.5"'),
         ("#3f3f3f", 'circle cx="53" cy="54" r="8"'), ("#d0cfce", 'circle cx="53" cy="54" r="3.5"')],
        'path d="M32 14V19M40 14V19M48 14V19M56 14V19M64 14V19"|path d="M39 32V44"'),
    "heritage tram": _art(  # an old streetcar from the side: cream and green, a clerestory roof, its trolley pole
        # up to the wire, a row of windows, two bogies on the rail
        [("#3f3f3f", 'path d="M25 14L43 3.5L44.5 5.5L28.5 14z"'),
         ("#d0cfce", 'path d="M8 20C8 17 10 14 14 14H58C62 14 64 17 64 20z"'),
         ("#ffffff", 'path d="M6 24C6 21.5 8 20 10 20H62C64 20 66 21.5 66 24V38H6z"'),
         ("#5c9e31", 'path d="M6 38H66V50C66 52 64 53 62 53H10C8 53 6 52 6 50z"'),
         *(("#92d3f5", f'path d="M{x} 24h8v10h-8z"') for x in (10, 21, 32, 43, 54)),
         *(("#3f3f3f", f'circle cx="{x}" cy="57.5" r="4.5"') for x in (15, 25, 47, 57))],
        'path d="M2 62H70"'),
    "glass hospital": _art(  # a modern hospital: a white block with bands of blue glass, a red cross on its roof
        # tower, a blue H sign and a glass entrance under a canopy
        [("#ffffff", 'path d="M24 8H48V24H24z"'), ("#d22f27", 'path d="M33 10h6v4h4v6h-4v2.5h-6V20h-4v-6h4z"'),
         ("#ffffff", 'path d="M6 24H66V64H6z"'),
         ("#61b2e4", 'path d="M10 29H62V35H10z"'), ("#61b2e4", 'path d="M10 40H62V46H10z"'),
         ("#1e50a0", 'path d="M10 51H20V61H10z"'), ("#92d3f5", 'path d="M28 53H44V64H28z"'),
         ("#1e50a0", 'path d="M24 50H48V53H24z"')],
        'path d="M18.5 29v6M27 29v6M35.5 29v6M44 29v6M52.5 29v6M18.5 40v6M27 40v6M35.5 40v6M44 40v6M52.5 40v6"|'
        'path d="M13 53.5v5M17 53.5v5M13 56h4"|path d="M36 53v11"'),
    "fire pit": _art(  # a campfire: flames on a log, a row of stones in front (each part ends where the next
        # one begins, so the pen draws no hidden edge)
        [("#e27022", 'path d="M19 48C13 40 16 31 23 24C23 30 26 33 28 34C27 24 32 14 40 7C40 17 46 22 48 30C50 26 50 '
                     '22 49 19C57 28 59 40 53 48z"'),
         ("#f1b31c", 'path d="M27 48C24 43 26 38 31 34C32 38 34 40 35 41C35 35 38 29 42 25C42 32 47 37 47 42C47 45 46 '
                     '47 45 48z"'),
         ("#a57939", 'path d="M13 48H59C60.7 48 62 49.3 62 51S60.7 54 59 54H13C11.3 54 10 52.7 10 51S11.3 48 13 48z"'),
         *((c, f'ellipse cx="{x}" cy="59" rx="8" ry="5"') for c, x in (
             ("#d0cfce", 10), ("#9b9b9a", 27), ("#d0cfce", 44), ("#9b9b9a", 61)))],
        'path d="M13 48C14.7 48 16 49.3 16 51S14.7 54 13 54"'),
    "dome tent": _art(  # a dome tent: an orange dome on two crossed poles, its yellow door rolled open, guy lines
        [("#e27022", 'path d="M8 60C9 38 21 22 36 22S63 38 64 60z"'),
         ("#f1b31c", 'path d="M25 60C25 48 29 40 36 37C43 40 47 48 47 60z"'),
         ("#3f3f3f", 'path d="M30 60C30.5 51 33 45 36 43C39 45 41.5 51 42 60z"')],
        'path d="M15 60C18 40 26 27 36 22M57 60C54 40 46 27 36 22"|path d="M8 60L2 64M64 60L70 64"|'
        'path d="M2 60H70"'),
    "blue tractor": _art(  # a blue tractor with a cab, front on the left: a long bonnet and grille, an exhaust, a
        # big rear wheel under the cab and a small front one
        [("#3f3f3f", 'path d="M20 12H22.5V28H20z"'),
         ("#1e50a0", 'path d="M5 44V31C5 29 6 28 8 28H38V44z"'), ("#d0cfce", 'path d="M2 30H5V43H2z"'),
         ("#ffffff", 'path d="M36 10H64V14H36z"'), ("#92d3f5", 'path d="M41 17H59V31H41z"'),
         ("#3f3f3f", 'circle cx="50" cy="50" r="14"'), ("#f1b31c", 'circle cx="50" cy="50" r="6"'),
         ("#3f3f3f", 'circle cx="16" cy="55" r="8"'), ("#f1b31c", 'circle cx="16" cy="55" r="3.5"')],
        'path d="M9 35H25"|path d="M46 28L52 25"|path d="M38 28V14H62V42"',
        fills=(("#1e50a0", 'path d="M38 14H62V42H38z"'),)),
    "floating jetty": _art(  # a floating jetty: a plank deck on grey floats in the water between two mooring
        # piles, a red and white lifebuoy hung on the left one (the water a fill: the floats hide its surface)
        [*(("#9b9b9a", f'path d="M{x} 44H{x + 14}C{x + 14} 49 {x + 11} 51 {x + 7} 51S{x} 49 {x} 44z"')
           for x in (13, 29, 45)),
         ("#a57939", 'path d="M10 36H62V44H10z"'), ("#6a462f", 'path d="M4 24H10V62H4z"'),
         ("#6a462f", 'path d="M62 30H68V62H62z"'),
         ("#d22f27", 'circle cx="15.5" cy="29.5" r="5.5"'), ("#ffffff", 'circle cx="15.5" cy="29.5" r="2.75"')],
        'path d="M10 47H13.5M26.5 47H29.5M42.5 47H45.5M58.5 47H62M10 58H62"|path d="M28 36V44M44 36V44"|'
        'path d="M15.5 24V26.75M18.25 29.5H21"|'
        'path d="M15 53C18 51 21 51 24 53M45 53C48 51 51 51 54 53"',
        fills=(("#92d3f5", 'path d="M10 47H62V58H10z"'),)),
    "twin silos": _art(  # two concrete grain silos side by side under domed caps, a catwalk between their tops, a
        # grain spout down the right one, a door at the foot of the left
        [("#3f3f3f", 'path d="M31.5 9H38.5V12H31.5z"'),
         ("#9b9b9a", 'path d="M9 14C9 8 14 5 20.5 5S32 8 32 14z"'), ("#d0cfce", 'path d="M9 14H32V64H9z"'),
         ("#9b9b9a", 'path d="M38 14C38 8 43 5 49.5 5S61 8 61 14z"'), ("#d0cfce", 'path d="M38 14H61V64H38z"'),
         ("#9b9b9a", 'path d="M61 20L68 46V64H64V48L61 36z"'), ("#6a462f", 'path d="M15 52H23V64H15z"')],
        'path d="M9 26H32M9 38H32M38 26H61M38 38H61M38 50H58"|path d="M2 64H70"'),
    "full shopping cart": _art(  # a supermarket trolley full of shopping: greens, a baguette, a milk carton and
        # an orange over the rim of its wire basket, the push handle on the left
        [("#3f3f3f", 'path d="M2 14H9L15 26H12.2L7.5 17H2z"'),
         ("#5c9e31", 'path d="M16 26C14 20 17 15 21 16C22 12 27 11 29 15C31.5 15 32 18 31 21L30 26z"'),
         ("#e2b49b", 'path d="M32 26L43 7.5C44 6 46 5.5 47 6.5S48 9 47 10.5L38 26z"'),
         ("#ffffff", 'path d="M47 16H56V26H47z"'), ("#61b2e4", 'path d="M47 16L49 12H54L56 16z"'),
         ("#e27022", 'circle cx="61" cy="21" r="5"'),
         ("#d0cfce", 'path d="M13 26H66L58 48H20z"'),
         ("#3f3f3f", 'path d="M20 51H59V54H20z"'), ("#3f3f3f", 'circle cx="23" cy="60" r="4"'),
         ("#3f3f3f", 'circle cx="55" cy="60" r="4"')],
        'path d="M32 26L33 48M46 26L45 48M16.5 37H62.5"|path d="M20 48V51M58 48V51"|path d="M23 54V56M55 54V56"|'
        'path d="M40 12L43 14M37 17L40 19"'),
    "brick school": _art(  # a two-storey brick school: a white pediment over its door with a clock, a flag on
        # the roof, two rows of tall windows, steps up to a blue double door
        [("#3f3f3f", 'path d="M35 1H37V8.7H35z"'), ("#1e50a0", 'path d="M37 1H46V7H37z"'),
         ("#e27022", 'path d="M6 22H66V62H6z"'), ("#d0cfce", 'path d="M4 18H68V22H4z"'),
         ("#ffffff", 'path d="M22 18L36 8L50 18z"'), ("#ffffff", 'circle cx="36" cy="30" r="5"'),
         *(("#92d3f5", f'path d="M{x} {y}h6v9h-6z"') for x in (10, 20, 46, 56) for y in (26, 42)),
         ("#1e50a0", 'path d="M29 42H43V62H29z"'), ("#d0cfce", 'path d="M25 62H47V65H25z"')],
        'path d="M36 30V27.5M36 30H38"|path d="M36 42V62"'),
    "grand hotel": _art(  # a grand hotel: a cream facade under a dark mansard roof with dormers, a flag on top,
        # rows of windows, a red canopy over the door
        [("#3f3f3f", 'path d="M35 2H37V12H35z"'), ("#d22f27", 'path d="M37 2H46V7H37z"'),
         ("#3f3f3f", 'path d="M10 22L14 12H58L62 22z"'),
         *(("#ffffff", f'path d="M{x} 14h6v8h-6z"') for x in (19, 33, 47)),
         ("#fadcbc", 'path d="M8 22H64V64H8z"'),
         *(("#92d3f5", f'path d="M{x} {y}h6v7h-6z"') for x in (13, 24, 42, 53) for y in (27, 39)),
         ("#92d3f5", 'path d="M31 27h10v7h-10zM31 39h10v7h-10z"'),
         ("#92d3f5", 'path d="M30 53H42V64H30z"'), ("#d22f27", 'path d="M25 48H47L50 53H22z"')],
        'path d="M36 53V64"|path d="M8 50H22M50 50H64"'),
    "fairy-tale castle": _art(  # a fairy-tale castle: a pink keep with its gate between two round towers under blue
        # cone roofs, pennants on top
        [("#3f3f3f", 'path d="M13 2H14.5V10.5H13zM57.5 2H59V10.5H57.5z"'),
         ("#d22f27", 'path d="M14.5 2L20 4.5L14.5 7zM59 2L64.5 4.5L59 7z"'),
         ("#1e50a0", 'path d="M6 26L13.75 10L21.5 26zM50.5 26L58.25 10L66 26z"'),
         ("#ffb3c1", 'path d="M21.5 30H50.5V64H21.5z"'),
         ("#ffb3c1", 'path d="M21.5 30V24H26V27H30V24H34V27H38V24H42V27H46V24H50.5V30z"'),
         ("#ffb3c1", 'path d="M8 26H19.5V64H8zM52.5 26H64V64H52.5z"'),
         ("#6a462f", 'path d="M29 64V52C29 48 32 45 36 45S43 48 43 52V64z"'),
         ("#92d3f5", 'path d="M12 34C12 32.3 12.9 31 13.75 31S15.5 32.3 15.5 34V40H12z'
                     'M56.5 34C56.5 32.3 57.4 31 58.25 31S60 32.3 60 34V40H56.5z'
                     'M34 34C34 32.3 34.9 31 36 31S38 32.3 38 34V39H34z"')],
        'path d="M19.5 26V64M52.5 26V64"|path d="M36 45V64"'),
    "space rocket": _art(  # a tall white launch rocket standing on its fins: a pointed red nose, black bands between
        # its stages, a round window, flame below
        [("#e27022", 'path d="M30 58H42C42 63 39 67 36 70C33 67 30 63 30 58z"'),
         ("#d22f27", 'path d="M28 42L18 54V60H28zM44 42L54 54V60H44z"'),
         ("#ffffff", 'path d="M28 16H44V58H28z"'), ("#d22f27", 'path d="M28 16C28 10 31 5 36 2C41 5 44 10 44 16z"'),
         ("#3f3f3f", 'path d="M28 32H44V35H28zM28 46H44V49H28z"'), ("#92d3f5", 'circle cx="36" cy="24" r="3.5"')],
        'path d="M36 58V61"'),
    "battenburg ambulance": _art(  # a yellow van ambulance, front on the left: green and yellow checks along its
        # side, a blue light on the roof, its windscreen and cab window
        [("#61b2e4", 'path d="M22 11H30V14H22z"'),
         ("#fcea2b", 'path d="M4 52V40C4 37 6 35 9 34L15 22C16 20 18 14 22 14H66C67.1 14 68 14.9 68 16V52'
                     'H60.5A7.5 7.5 0 0 0 45.5 52H23.5A7.5 7.5 0 0 0 8.5 52z"'),
         ("#92d3f5", 'path d="M16 22H28V32H11z"'),
         *(("#5c9e31", f'path d="M{x} 38h6v6h-6z"') for x in (32, 44, 56)),
         ("#5c9e31", 'path d="M38 44h6v6h-6z"'),
         ("#3f3f3f", 'circle cx="16" cy="53" r="6"'), ("#d0cfce", 'circle cx="16" cy="53" r="2.5"'),
         ("#3f3f3f", 'circle cx="53" cy="53" r="6"'), ("#d0cfce", 'circle cx="53" cy="53" r="2.5"')],
        'path d="M30 16V52"|path d="M5 42h3"'),
    "twinkling star": _art(  # a twinkling star: four long points with curved sides
        [("#fcea2b", 'path d="M36 4C38 26 44 33 68 36C44 39 38 46 36 68C34 46 28 39 4 36C28 33 34 26 36 4z"')]),
    "jet fountain": _art(  # a round fountain: a stone basin full of water, a tall jet falling back to both sides
        [("#92d3f5", 'path d="M33 14C26 12 18 18 15 34H18.5C21 22 27 17 33 18z"'),
         ("#92d3f5", 'path d="M39 14C46 12 54 18 57 34H53.5C51 22 45 17 39 18z"'),
         ("#92d3f5", 'path d="M33 43V20C33 16 34 12 36 7C38 12 39 16 39 20V43z"'),
         ("#61b2e4", 'path d="M8 48C8 44.5 20 43 36 43S64 44.5 64 48z"'),
         ("#d0cfce", 'path d="M8 48H64V58C64 61 62 62 59 62H13C10 62 8 61 8 58z"')],
        'path d="M14 53h4M26 53h4M42 53h4M54 53h4"'),
    "rescue helicopter": _art(  # a red and white rescue helicopter, its nose on the right: a round cabin with a
        # big window, a tail boom to the left with its rotor, the main rotor over it, a float below
        [("#3f3f3f", 'path d="M10 10H62V14H10z"'), ("#3f3f3f", 'path d="M35 14H39V22H35z"'),
         ("#d22f27", 'path d="M3 20H10V38H3z"'),
         ("#d22f27", 'path d="M10 26H30V34H10z"'),
         ("#ffffff", 'path d="M30 26C30 23.8 31.8 22 34 22H50C58 22 64 28 64 36C64 42 60 46 54 46H34C31.8 46 30 44.2 '
                     '30 42z"'),
         ("#92d3f5", 'path d="M50 26C55 26 59 30 60 35H50z"'),
         ("#d22f27", 'path d="M30 36H64C63 42 59 46 54 46H34C31.8 46 30 44.2 30 42z"'),
         ("#3f3f3f", 'path d="M32 46H62V51H32z"')]),
})


# --- third pictures, round thirds10 (issue 12: "a second and third picture for every label that has one"): apple
# tree, cactus, strawberry, watermelon, pineapple, ... each another kind or view of the thing than its two pictures,
# added last to the label's candidates so "replace the X" twice reaches it. Most are layers of closed shapes
# (_thirds10_layers): each is filled whole and the pen draws only what of its outline no later shape covers.


def _thirds10_ellipse(cx: float, cy: float, rx: float, ry: float, rot: float = 0.0,
                      n: int = 72) -> list[tuple[float, float]]:
    """The outline of an ellipse turned ``rot`` degrees, as n points."""
    a = math.radians(rot)
    return [(cx + rx * math.cos(t) * math.cos(a) - ry * math.sin(t) * math.sin(a),
             cy + rx * math.cos(t) * math.sin(a) + ry * math.sin(t) * math.cos(a))
            for t in (2 * math.pi * k / n for k in range(n))]


def _thirds10_arc(cx: float, cy: float, rx: float, ry: float, t0: float, t1: float,
                  n: int = 36) -> list[tuple[float, float]]:
    """Points along an ellipse's arc from angle t0 to t1 (degrees, clockwise on the page from the right)."""
    return [(cx + rx * math.cos(math.radians(t0 + (t1 - t0) * k / n)),
             cy + ry * math.sin(math.radians(t0 + (t1 - t0) * k / n))) for k in range(n + 1)]


def _thirds10_scaled(points: list[tuple[float, float]], about: tuple[float, float], sx: float,
                     sy: float | None = None) -> list[tuple[float, float]]:
    sy = sx if sy is None else sy
    return [(about[0] + (x - about[0]) * sx, about[1] + (y - about[1]) * sy) for x, y in points]


def _thirds10_inside(poly: list[tuple[float, float]], pts: np.ndarray) -> np.ndarray:
    """Which of the points (N x 2) lie inside the closed polygon (even-odd rule)."""
    q = np.asarray(poly, dtype=float)
    x0, y0, x1, y1 = q[:, 0], q[:, 1], np.roll(q[:, 0], -1), np.roll(q[:, 1], -1)
    px, py = pts[:, :1], pts[:, 1:]
    crosses = ((y0 > py) != (y1 > py)) & (px < x0 + (py - y0) * (x1 - x0) / np.where(y1 == y0, 1e-9, y1 - y0))
    return crosses.sum(axis=1) % 2 == 1


def _thirds10_poly(points: list[tuple[float, float]], closed: bool = True) -> str:
    return 'path d="M' + "L".join(f"{_num(x)} {_num(y)}" for x, y in points) + ('z"' if closed else '"')


def _thirds10_layers(parts: list[tuple[str, list[tuple[float, float]]]], details: str = "") -> tuple[str, str]:
    """(colour layer, line layer) of closed shapes (fill, outline points) drawn in order, later on top: each is
    filled whole, and its outline is drawn where no later shape covers it (the pen draws no hidden edge, and the
    edge between two shapes is drawn once, by the one in front). details: inner lines, as for _art."""
    fills, lines = [], []
    for i, (fill, poly) in enumerate(parts):
        fills.append((fill, _thirds10_poly(poly)))
        ring = [*poly, poly[0]]
        samples = [(x0 + (x1 - x0) * k / n, y0 + (y1 - y0) * k / n)
                   for (x0, y0), (x1, y1) in zip(ring, ring[1:], strict=False)
                   for n in (max(1, math.ceil(math.hypot(x1 - x0, y1 - y0) / 0.4)),) for k in range(n)]
        pts = np.asarray(samples)
        hidden = np.zeros(len(pts), dtype=bool)
        for _, later in parts[i + 1:]:
            hidden |= _thirds10_inside(later, pts)
        if not hidden.any():
            lines.append(_thirds10_poly(poly))
            continue
        start = int(np.argmax(hidden))  # walk round from a hidden point: each visible run is one open line
        order = [*range(start, len(pts)), *range(start)]
        run: list[tuple[float, float]] = []
        for k in [*order, order[0]]:
            if hidden[k]:
                if len(run) > 1:
                    lines.append(_thirds10_poly([*run, samples[k]], closed=False))
                run = []
            else:
                run.append(samples[k] if run else samples[k - 1])
                if len(run) == 1:
                    run.append(samples[k])
    return _art([], "|".join([*lines, *(el for el in details.split("|") if el.strip())]), fills=tuple(fills))


def _thirds10_frill(cx: float, cy: float, rx: float, ry: float, waves: int,
                    depth: float) -> list[tuple[float, float]]:
    """An ellipse with ``waves`` round bumps on its edge (a tree's crown), as points."""
    return [(cx + rx * f * math.cos(t), cy + ry * f * math.sin(t))
            for t in (2 * math.pi * k / (waves * 12) for k in range(waves * 12))
            for f in (1 + depth * abs(math.sin(waves * t / 2)),)]


def _thirds10_circle(cx: float, cy: float, r: float) -> list[tuple[float, float]]:
    return _thirds10_ellipse(cx, cy, r, r, n=36)


def _thirds10_cloud(circles: list[tuple[float, float, float]], flat: float | None = None) -> list[tuple[float, float]]:
    """The outline of a cloud: what of the circles' edges (cx, cy, r) lies outside every other circle, in order
    round its middle (the circles make a shape every ray from the middle leaves once); cut flat at y = ``flat``."""
    pts = []
    for i, (cx, cy, r) in enumerate(circles):
        for x, y in _thirds10_ellipse(cx, cy, r, r, n=90):
            if all(math.hypot(x - ox, y - oy) >= orr - 1e-6 for j, (ox, oy, orr) in enumerate(circles) if j != i):
                pts.append((x, min(y, flat) if flat is not None else y))
    mx = sum(x for x, _ in pts) / len(pts)
    my = sum(y for _, y in pts) / len(pts)
    return sorted(pts, key=lambda p: math.atan2(p[1] - my, p[0] - mx))


def _thirds10_coin(cx: float, top: float, rx: float, ry: float, thick: float) -> list[tuple[float, float]]:
    """A coin lying flat seen from in front and above: its rim's band and the face on top, one outline."""
    return [*_thirds10_arc(cx, top, rx, ry, 180, 360), *_thirds10_arc(cx, top + thick, rx, ry, 0, 180)]


def _thirds10_limb(points: list[tuple[float, float]], width: float) -> list[tuple[float, float]]:
    """The outline of a stalk or a twig ``width`` thick along a polyline, round at both ends, as points."""
    r = width / 2
    dirs = [((x1 - x0) / math.hypot(x1 - x0, y1 - y0), (y1 - y0) / math.hypot(x1 - x0, y1 - y0))
            for (x0, y0), (x1, y1) in zip(points, points[1:], strict=False)]
    normals = [(-dy, dx) for dx, dy in dirs]

    def side(s: float) -> list[tuple[float, float]]:
        out = []
        for i, (x, y) in enumerate(points):
            if i in (0, len(points) - 1):
                nx, ny = normals[min(i, len(normals) - 1)]
                out.append((x + s * r * nx, y + s * r * ny))
            else:
                (ax, ay), (bx, by) = normals[i - 1], normals[i]
                k = s * r / (1 + ax * bx + ay * by)
                out.append((x + k * (ax + bx), y + k * (ay + by)))
        return out

    def cap(x: float, y: float, d: tuple[float, float]) -> list[tuple[float, float]]:
        a = math.atan2(d[1], d[0])  # half a circle round the end, from the left side to the right
        return [(x + r * math.cos(a + math.pi / 2 - math.pi * k / 8),
                 y + r * math.sin(a + math.pi / 2 - math.pi * k / 8)) for k in range(1, 8)]

    (ex, ey), (sx, sy) = points[-1], points[0]
    return [*side(1.0), *cap(ex, ey, dirs[-1]), *side(-1.0)[::-1], *cap(sx, sy, (-dirs[0][0], -dirs[0][1]))]


def _thirds10_star(cx: float, cy: float, r0: float, r1: float, n: int, turn: float = 0.0) -> list[tuple[float, float]]:
    """A star of n points between radii r1 (its tips) and r0 (between them): a jagged leaf seen face on."""
    return [(cx + r * math.cos(a), cy + r * math.sin(a))
            for k in range(2 * n) for r, a in (((r1 if k % 2 == 0 else r0), math.radians(turn) + math.pi * k / n),)]


def _thirds10_rounded(x0: float, y0: float, x1: float, y1: float, r: float, top: bool = True,
                      bottom: bool = True) -> list[tuple[float, float]]:
    """A rectangle with its top and/or bottom corners rounded to radius r, as points."""
    return [*(_thirds10_arc(x1 - r, y1 - r, r, r, 0, 90, 6) if bottom else [(x1, y1)]),
            *(_thirds10_arc(x0 + r, y1 - r, r, r, 90, 180, 6) if bottom else [(x0, y1)]),
            *(_thirds10_arc(x0 + r, y0 + r, r, r, 180, 270, 6) if top else [(x0, y0)]),
            *(_thirds10_arc(x1 - r, y0 + r, r, r, 270, 360, 6) if top else [(x1, y0)])]


_T10_STRAWBERRY = _bezier((36, 66), (22, 60), (10, 46), (12, 30), (13, 21), (22, 17), (36, 19), (50, 17), (59, 21),
                          (60, 30), (62, 46), (50, 60), (36, 66), n=16)[:-1]

SKETCHBOT_SVGS.update({
    "apple harvest tree": _thirds10_layers(  # an apple tree at harvest: a wide crown full of red apples on a short
        # trunk, two apples fallen in the grass on the left and a basket heaped with apples at its foot on the right
        [("#a57939", [(31, 64), (33, 38), (39, 38), (41, 64)]),
         ("#5c9e31", _thirds10_frill(36, 24, 31, 18, 10, 0.07)),
         *(("#d22f27", _thirds10_circle(x, y, 3.3)) for x, y in
           ((14, 22), (24, 14), (37, 10), (50, 14), (60, 23), (20, 32), (33, 24), (46, 28), (55, 35), (28, 37),
            (42, 38))),
         ("#d22f27", _thirds10_circle(13, 61, 3)), ("#d22f27", _thirds10_circle(21, 61.5, 2.5)),
         *(("#d22f27", _thirds10_circle(x, y, 3.3)) for x, y in ((50.5, 55), (56, 54), (61.5, 55), (53.5, 51),
                                                                  (59, 51))),
         ("#f4aa41", [(46, 56), (66, 56), (63, 65), (49, 65)])],
        "|".join(f'path d="M{x} {y - 3.3}l1-2"' for x, y in ((24, 14), (37, 10), (50, 14), (33, 24), (46, 28)))
        + '|path d="M47.6 60.5H64.4"'),
    "prickly pear cactus": _thirds10_layers(  # a prickly pear: flat oval pads grown one out of another, tufts of
        # spines, red fruits on the rims of the top pads
        [("#d22f27", _thirds10_ellipse(12.5, 5.5, 2.4, 3.2, -40)),
         ("#d22f27", _thirds10_ellipse(19.5, 3.8, 2.4, 3.2, -10)), ("#d22f27", _thirds10_ellipse(52, 16, 2.4, 3.2, 20)),
         ("#5c9e31", _thirds10_ellipse(18, 15, 6.5, 9.5, -30)),
         ("#5c9e31", _thirds10_ellipse(28, 31, 8.5, 12.5, -18)), ("#5c9e31", _thirds10_ellipse(47, 31, 8, 12, 22)),
         ("#5c9e31", _thirds10_ellipse(36, 50, 12, 15))],
        "|".join(f'path d="M{x - .7} {y - .7}l1.4 1.4M{x + .7} {y - .7}l-1.4 1.4"' for x, y in
                 ((30, 44), (42, 44), (36, 51), (29, 57), (43, 57), (36, 61), (26, 24), (31, 31), (24, 35),
                  (17, 11), (19, 18), (46, 23), (49, 31), (44, 36)))),
    "halved strawberry": _thirds10_layers(  # a strawberry cut in half from its leaves to its tip: the red skin round
        # pink flesh, a white heart, the green leaves and stalk on top
        [("#d22f27", _T10_STRAWBERRY),
         ("#ffa7c0", _thirds10_scaled(_T10_STRAWBERRY, (36, 42), 0.84)),
         ("#ffffff", _bezier((36, 27), (30, 34), (31, 47), (36, 55), (41, 47), (42, 34), (36, 27), n=12)[:-1]),
         ("#5c9e31", [(35, 5), (38, 5), (38, 17), (35, 17)]),
         ("#5c9e31", [(20, 23), (17, 15), (27, 17), (29, 10), (36, 15), (43, 10), (45, 17), (55, 15), (52, 23),
                      (45, 21), (36, 23), (27, 21)])],
        'path d="M27 33c1 3 2 7 2 11M45 33c-1 3-2 7-2 11M22 38c1 2 1.5 4 2 6M50 38c-1 2-1.5 4-2 6"'),
    "half watermelon": _thirds10_layers(  # half a watermelon lying cut face up: the striped rind round the red face,
        # a band of white, black pips
        [("#5c9e31", [*_thirds10_arc(36, 36, 31, 27, 0, 180)]),
         ("#b1cc33", _thirds10_ellipse(36, 36, 31, 11)),
         ("#ffffff", _thirds10_ellipse(36, 36.4, 28.6, 9.4)),
         ("#ea5a47", _thirds10_ellipse(36, 36.7, 26.4, 8.2)),
         *(("#3f3f3f", _thirds10_ellipse(x, y, 1, 1.4, 20 if x > 36 else -20, n=16)) for x, y in
           ((22, 34), (30, 32), (40, 32), (48, 34), (26, 39), (36, 37), (46, 39), (17, 37.5), (55, 37.5)))],
        'path d="M13 53C18 49 20 50 22 48M22 60C28 54 30 52 32 49M40 62C43 57 45 53 46 48M55 56C57 52 57 50 58 47"'),
    "halved pineapple": _thirds10_layers(  # a pineapple cut in half from its crown down: the yellow flesh and its
        # pale core inside the rind, under the crown of spiky leaves
        [("#5c9e31", _thirds10_ellipse(25, 18, 3, 10, -45)), ("#5c9e31", _thirds10_ellipse(47, 18, 3, 10, 45)),
         ("#b1cc33", _thirds10_ellipse(30, 15, 3.2, 11, -20)), ("#b1cc33", _thirds10_ellipse(42, 15, 3.2, 11, 20)),
         ("#5c9e31", _thirds10_ellipse(36, 13, 3.5, 12)),
         ("#a57939", _thirds10_ellipse(36, 47, 19, 22)),
         ("#fcea2b", _thirds10_ellipse(36, 47, 14, 17)),
         ("#fcf3c8", _thirds10_ellipse(36, 47, 3, 15.5))],
        "|".join(f'path d="M{_num(36 + 14 * math.cos(t))} {_num(47 + 17 * math.sin(t))}'
                 f'L{_num(36 + 19 * math.cos(t))} {_num(47 + 22 * math.sin(t))}"'
                 for t in (2 * math.pi * (k + 0.5) / 14 for k in range(14)))),
    "celery in a glass": _thirds10_layers(  # celery sticks standing in a glass of water, their leafy tops out of it
        [*(("#5c9e31", _thirds10_star(x, y, 6.5, 11, 8, t)) for x, y, t in ((16, 13, -80), (36, 12, -90),
                                                                               (56, 13, -100))),
         ("#b1cc33", _thirds10_limb([(28, 50), (18, 17)], 8.5)), ("#b1cc33", _thirds10_limb([(44, 50), (54, 17)], 8.5)),
         ("#b1cc33", _thirds10_limb([(36, 50), (36, 14)], 9)),
         ("#eaf6fd", [(22, 40), (50, 40), (48, 66), (24, 66)]),
         ("#92d3f5", [(22.6, 48), (49.4, 48), (48, 66), (24, 66)])],
        'path d="M18.6 22l5.5 18M21.8 21l4.6 19M53.4 22l-5.5 18M50.2 21l-4.6 19M34 20v20M38 20v20"|'
        'path d="M44 43l-1.5 19"'),
    "bouquet of sunflowers": _thirds10_layers(  # three sunflowers on long stems, leaves among them, tied with a red
        # ribbon
        [("#5c9e31", _thirds10_limb([(20, 24), (35, 50), (30, 67)], 3.2)),
         ("#5c9e31", _thirds10_limb([(52, 24), (37, 50), (42, 67)], 3.2)),
         ("#5c9e31", _thirds10_limb([(36, 20), (36, 67)], 3.2)),
         ("#5c9e31", _thirds10_ellipse(22, 44, 3.8, 9, -55)), ("#5c9e31", _thirds10_ellipse(50, 44, 3.8, 9, 55)),
         *(f for cx, cy, r in ((19, 22, 12), (53, 22, 12), (36, 16, 13)) for f in (
             ("#fcea2b", _thirds10_frill(cx, cy, r, r, 12, 0.22)), ("#6a462f", _thirds10_circle(cx, cy, r * 0.45)))),
         ("#d22f27", [(29, 50), (36, 54), (43, 50), (43, 60), (36, 56), (29, 60)]),
         ("#d22f27", _thirds10_circle(36, 55, 2.8))],
        ""),
    "rainbow between clouds": _thirds10_layers(  # a rainbow arched from one cloud to another
        [*((fill, [*_thirds10_arc(36, 52, r, r, 180, 360), *_thirds10_arc(36, 52, r - 4, r - 4, 360, 180)])
           for fill, r in (("#d22f27", 30), ("#f1b31c", 26), ("#fcea2b", 22), ("#5c9e31", 18), ("#61b2e4", 14))),
         ("#ffffff", _thirds10_cloud([(6, 54, 5), (12, 49, 6.5), (19, 53, 5), (12, 57, 5)], flat=60)),
         ("#ffffff", _thirds10_cloud([(53, 54, 5), (60, 49, 6.5), (67, 53, 4.5), (60, 57, 5)], flat=60))]),
    "stack of coins": _thirds10_layers(  # gold coins stacked a little askew, the top one's face and rim
        [*(("#f1b31c", _thirds10_coin(33 + dx, 58 - 5 * k, 20, 6, 4.5)) for k, dx in
           enumerate((0, 2, -1, 1.5, -0.5, 1))),
         ("#fcea2b", _thirds10_ellipse(34, 33, 20, 6)), ("#f1b31c", _thirds10_ellipse(34, 33, 14.5, 3.9))]),
    "imperial crown": _thirds10_layers(  # a king's state crown: a red velvet cap under gold arches, an orb and a
        # cross on top, jewels on its gold band and a white fur rim
        [("#d22f27", _thirds10_arc(36, 46, 17, 27, 180, 360)),
         ("#f1b31c", _thirds10_limb(_bezier((18, 46), (17, 30), (26, 19), (36, 18), n=10), 4)),
         ("#f1b31c", _thirds10_limb(_bezier((54, 46), (55, 30), (46, 19), (36, 18), n=10), 4)),
         ("#f1b31c", _thirds10_limb([(36, 46), (36, 18)], 4)),
         ("#f1b31c", _thirds10_limb([(36, 3), (36, 11)], 2.6)),
         ("#f1b31c", _thirds10_limb([(32.5, 6), (39.5, 6)], 2.6)),
         ("#fcea2b", _thirds10_circle(36, 13.5, 4.2)),
         ("#f1b31c", [(16, 44), (56, 44), (56, 55), (16, 55)]),
         ("#61b2e4", _thirds10_ellipse(25, 49.5, 3, 2.6)), ("#d22f27", _thirds10_ellipse(36, 49.5, 3.4, 3)),
         ("#5c9e31", _thirds10_ellipse(47, 49.5, 3, 2.6)),
         ("#ffffff", _thirds10_rounded(13, 54, 59, 63, 3))]),
    "prize rosette": _thirds10_layers(  # a blue prize ribbon: a pleated rosette round a gold middle, two tails
        # hanging below it with notched ends
        [("#1e50a0", [(29, 38), (37, 42), (31, 66), (27, 61.5), (22, 65)]),
         ("#1e50a0", [(43, 38), (35, 42), (41, 66), (45, 61.5), (50, 65)]),
         ("#61b2e4", _thirds10_frill(36, 27, 21, 21, 18, 0.09)),
         ("#1e50a0", _thirds10_circle(36, 27, 13.5)),
         ("#f1b31c", _thirds10_circle(36, 27, 9))],
        "|".join(f'path d="M{_num(36 + 14.5 * math.cos(t))} {_num(27 + 14.5 * math.sin(t))}'
                 f'L{_num(36 + 20.5 * math.cos(t))} {_num(27 + 20.5 * math.sin(t))}"'
                 for t in (2 * math.pi * k / 18 for k in range(18))) + '|circle cx="36" cy="27" r="5.5"'),
    "boarding pass": _thirds10_layers(  # a boarding pass: a white card under a blue band with a plane on it, lines
        # of print, a tear-off stub with a barcode past a dotted line
        [("#ffffff", _thirds10_rounded(4, 17, 68, 55, 3)),
         ("#1e50a0", _thirds10_rounded(4, 17, 68, 28, 3, bottom=False)),
         ("#ffffff", [(9, 21.8), (14, 21.8), (16.5, 18.8), (18.5, 18.8), (17.3, 21.8), (21, 21.8), (22.5, 22.8),
                      (21, 23.8), (17.3, 23.8), (18.5, 26.8), (16.5, 26.8), (14, 23.8), (9, 23.8), (8, 20.5),
                      (9.5, 20.5)])],
        "|".join(f'path d="M50 {y}v1.6"' for y in (29.5, 33, 36.5, 40, 43.5, 47, 50.5))
        + '|path d="M9 34h18M9 40h28M9 46h12M30 46h12"'
        + "|" + "|".join(f'path d="M{x} 36v13"' for x in (55, 57, 60, 61.5, 64))),
    "block of swiss cheese": _thirds10_layers(  # a block of Swiss cheese seen from in front and above: its three
        # faces, holes in each (the top's and the side's squashed as the faces are turned)
        [("#f1b31c", [(7, 34), (50, 34), (50, 63), (7, 63)]),
         ("#fcea2b", [(7, 34), (21, 19), (65, 19), (50, 34)]),
         ("#f4aa41", [(50, 34), (65, 19), (65, 48), (50, 63)]),
         *(("#e27022", _thirds10_ellipse(x, y, rx, ry, n=36)) for x, y, rx, ry in
           ((18, 44, 4.2, 3.8), (35, 53, 5, 4.5), (42, 41, 3, 2.8), (14, 56, 2.4, 2.2), (26, 55, 1.8, 1.7))),
         *(("#f1b31c", _thirds10_ellipse(x, y, rx, ry, n=36)) for x, y, rx, ry in
           ((29, 27, 4.5, 2), (47, 24, 3.2, 1.4), (40, 30, 2.6, 1.2))),
         *(("#e27022", _thirds10_ellipse(x, y, rx, ry, -45, n=36)) for x, y, rx, ry in
           ((57, 37, 2, 3.4), (59, 49, 1.8, 3)))]),
})

# the round's note, on a label of it that had none (the library's README lists the notes)
NOTES["cactus"] = (
    "third pictures (round thirds10) for labels that had two, drawn for sketchbot (sb:) unless named, another kind "
    "or view of each: apple tree (at harvest, a basket of apples at its foot), cactus (a prickly pear), strawberry "
    "(halved), watermelon (half of one), pineapple (halved), moon (OpenMoji's first quarter moon with a face, "
    "1F31B), celery (sticks in a glass of water), bouquet (sunflowers), rainbow (between two clouds), coin (a stack "
    "of them), crown (a king's state crown), ribbon (a prize rosette), ticket (a boarding pass) and cheese (a block "
    "of Swiss cheese). Looked at and left out: OpenMoji's reminder ribbon 1F397 (a third of its colour not "
    "outlined), a red and green mango (it read as an apple or a pear) and a hank of rope (its lines were much of "
    "it: it read as a ring or a collar).")


# --- third pictures for group thirds2 (issue 12: "a second and third picture for every label that has one"):
# building, shelf, computer, ... each another kind or view of the thing than its two pictures, added last to the
# label's candidates so "replace the X" twice reaches it.
SKETCHBOT_SVGS.update({
    "cube shelf": _art(  # a low white shelf unit of six square cubbies, two holding fabric bins with handle holes
        [("#ffffff", 'rect x="4" y="20" width="64" height="42"'),
         ("#d0cfce", 'rect x="8" y="24" width="17" height="15"'), ("#d0cfce", 'rect x="29" y="24" width="14" '
                                                                             'height="15"'),
         ("#d0cfce", 'rect x="47" y="24" width="17" height="15"'), ("#d0cfce", 'rect x="8" y="43" width="17" '
                                                                              'height="15"'),
         ("#d0cfce", 'rect x="29" y="43" width="14" height="15"'), ("#d0cfce", 'rect x="47" y="43" width="17" '
                                                                               'height="15"'),
         ("#d22f27", 'rect x="9" y="27" width="15" height="12"'), ("#61b2e4", 'rect x="48" y="46" width="15" '
                                                                              'height="12"'),
         ("#3f3f3f", 'rect x="6" y="62" width="4" height="3"'), ("#3f3f3f", 'rect x="62" y="62" width="4" '
                                                                            'height="3"')],
        'path d="M14.5 31h4M53.5 50h4"'),
    "retro computer": _art(  # an old all-in-one computer: a beige box with a small screen, a disk slot, a keyboard
        [("#d0cfce", 'rect x="18" y="4" width="36" height="46" rx="3"'),
         ("#b1cc33", 'rect x="23" y="9" width="26" height="22" rx="2"'),
         ("#9b9b9a", 'path d="M22 50h28v4H22z"'),
         ("#d0cfce", 'path d="M12 56h48l4 8H8z"')],
        'path d="M27 15h10M27 20h14M27 25h6"|path d="M38 40h10"|path d="M20 44.5h4"|path d="M14 60h44"'),
    "round glasses": _art(  # round reading glasses from the front: brown rims, pale lenses, the arms going back
        [("#6a462f", _limb([(8, 30), (3, 27)], 3)), ("#6a462f", _limb([(64, 30), (69, 27)], 3)),
         ("#6a462f", 'path d="M30 32C33 28 39 28 42 32L41 35C38 32 34 32 31 35z"'),
         ("#a57939", 'circle cx="19" cy="38" r="13"'), ("#a57939", 'circle cx="53" cy="38" r="13"'),
         ("#92d3f5", 'circle cx="19" cy="38" r="9.5"'), ("#92d3f5", 'circle cx="53" cy="38" r="9.5"')],
        'path d="M13 35l5-5M48 35l5-5"'),
    "pillar candle": _art(  # a thick red pillar candle on a saucer, its top seen a little from above, wax run down
        [("#d22f27", 'path d="M21 26a15 3.5 0 0 0 30 0v32c0 2-7 3-15 3s-15-1-15-3z"'),
         ("#ea5a47", 'ellipse cx="36" cy="26" rx="15" ry="3.5"'),
         ("#ea5a47", 'path d="M25 29v9c0 2.5 3 2.5 3 0v-8.4z"'),
         ("#ea5a47", 'path d="M40 29.5v5c0 2.5 3 2.5 3 0v-5.6z"'),
         ("#f1b31c", 'path d="M36 6c5 5 6 10 4 13-1 2-7 2-8 0-2-3-1-8 4-13z"'),
         ("#fcea2b", 'path d="M36 12c2 3 2 5 1 6.5-.5.8-1.5.8-2 0-1-1.5-1-3.5 1-6.5z"')],
        'path d="M36 20v6"|path d="M18 61a18 4 0 0 0 36 0M18 61A18 4 0 0 1 21 58.79M51 58.79A18 4 0 0 1 54 61"',
        fills=(("#ffffff", 'ellipse cx="36" cy="61" rx="18" ry="4"'),)),
    "rain shower": _art(  # a wide round rain shower head on an arm from the wall, seen a little from below, its water
        # falling in drops
        [("#9b9b9a", 'rect x="3" y="4" width="6" height="14" rx="1"'),
         ("#9b9b9a", _limb([(9, 9), (40, 9), (40, 14)], 4)),
         ("#d0cfce", 'path d="M24 14h32l6 7H18z"')]
        + [("#92d3f5", f'path d="M{x} {y}c1.5 2 2.5 3.5 2.5 4.5a2.5 2.5 0 0 1-5 0c0-1 1-2.5 2.5-4.5z"')
           for x, y in [(x, 26) for x in (24, 32, 40, 48, 56)] + [(x, 38) for x in (20, 28, 36, 44, 52, 60)]
           + [(x, 50) for x in (24, 32, 40, 48, 56)]],
        'path d="M22 21h36"'),
    "saucepan": _art(  # a deep saucepan with its lid on, from the side, a long handle to the right
        [("#3f3f3f", _limb([(54, 34), (68, 28)], 5)),
         ("#9b9b9a", 'path d="M8 30h46v26c0 3-3 5-6 5H14c-3 0-6-2-6-5z"'),
         ("#d0cfce", 'path d="M5 30C7 20 19 16 31 16S55 20 57 30z"'),
         ("#3f3f3f", 'path d="M27 16v-4c0-2 8-2 8 0v4z"')],
        'path d="M12 38v14"'),
    "fishing net": _art(  # a landing net: a hoop on a long wooden handle, its mesh bag hanging below
        [("#a57939", _limb([(40, 26), (66, 6)], 4)),
         ("#d0cfce", 'path d="M6 26C6 20 16 17 24 17S42 20 42 26C42 40 34 60 24 64C14 60 6 40 6 26z"'),
         ("#3f3f3f", 'path d="M6 26C6 20 16 17 24 17S42 20 42 26C42 32 34 33 24 33S6 32 6 26z"'),
         ("#ffffff", 'path d="M9 26C9 22 17 20 24 20S39 22 39 26C39 29 33 30 24 30S9 29 9 26z"')],
        'path d="M34.2 34.2l4.2 4.2M28.7 34.7l8.4 8.4M22.8 34.8l12.6 12.6M16.5 34.5l16.9 16.9M8.7 32.7l22.5 22.5'
        'M10 40l18.5 18.5M13.7 49.7l11.6 11.6M9.6 38.4l4.2-4.2M10.9 43.1l8.4-8.4M12.6 47.4l12.6-12.6'
        'M14.6 51.4l16.9-16.9M16.8 55.2l22.5-22.5M19.5 58.5L38 40"'),
    "humpback footbridge": _art(  # a wooden footbridge humped over a stream, red railings, a stone block at each end
        [("#9b9b9a", 'path d="M0 50h14v14H0z"'), ("#9b9b9a", 'path d="M58 50h14v14H58z"'),
         ("#d22f27", 'path d="M8.5 30.9h3v12.6h-3zM18.5 23.5h3v13.5h-3zM26.5 20.1h3v13.9h-'
                     '3zM34.5 19h3v14h-3zM42.5 20.1h3v13.9h-3zM50.5 23.5h3v13.5h-3zM60.5 30.9h3v12.6h-3z"'),
         ("#d22f27", 'path d="M4 34Q36 -2 68 34V38Q36 2 4 38z"'),
         ("#a57939", 'path d="M2 50Q36 14 70 50V56Q36 20 2 56z"')],
        'path d="M3 57h8M61 57h8"'),
    "china cabinet": _art(  # a tall wooden cabinet: plates behind its glass doors above, two wooden doors below
        [("#a57939", 'rect x="12" y="8" width="48" height="52"'),
         ("#6a462f", 'rect x="10" y="4" width="52" height="5"'),
         ("#92d3f5", 'rect x="16" y="12" width="19" height="24"'), ("#92d3f5", 'rect x="37" y="12" width="19" '
                                                                               'height="24"'),
         ("#ffffff", 'circle cx="25.5" cy="22" r="5"'), ("#ffffff", 'circle cx="46.5" cy="22" r="5"'),
         ("#a57939", 'rect x="16" y="40" width="19" height="16"'), ("#a57939", 'rect x="37" y="40" width="19" '
                                                                               'height="16"'),
         ("#3f3f3f", 'rect x="14" y="60" width="5" height="4"'), ("#3f3f3f", 'rect x="53" y="60" width="5" '
                                                                             'height="4"')],
        'path d="M16 30h19M37 30h19"|path d="M32 48h0M40 48h0"'),
    "twin lamp post": _art(  # an old lamp post: two round lit globes on curled arms, a third on top of the post
        [("#3f3f3f", 'path d="M28 58h16v6H28z"'), ("#3f3f3f", 'path d="M33.5 18h5v40h-5z"'),
         ("#3f3f3f", _limb([(34, 26), (26, 24), (23, 20), (23, 17)], 3)),
         ("#3f3f3f", _limb([(38, 26), (46, 24), (49, 20), (49, 17)], 3)),
         ("#fcea2b", 'circle cx="23" cy="12" r="5.5"'), ("#fcea2b", 'circle cx="49" cy="12" r="5.5"'),
         ("#fcea2b", 'circle cx="36" cy="9" r="5.5"')],
        'path d="M20 10l2-2M33 7l2-2M46 10l2-2"'),
    "spotted fawn": _art(  # a young deer standing, head on the left: big ears, thin legs, white spots on its back
        [("#6a462f", _limb([(33, 45), (34, 53), (33, 62)], 3.5)),
         ("#6a462f", _limb([(53, 44), (56, 52), (57, 62)], 3.5)),
         ("#a57939", _limb([(28, 45), (27, 53), (28, 62)], 3.5)),
         ("#a57939", _limb([(49, 45.5), (50, 53), (52, 62)], 3.5)),
         ("#a57939", _limb([(28, 36), (22, 26), (19, 19)], 7)),
         ("#a57939", 'path d="M58 30c3-2 6-1 5 2l-3 2z"'),
         ("#a57939", 'path d="M24 34C26 28 34 27 44 27S58 28 59 34C60 41 56 46 48 46H32C26 46 23 41 24 34z"'),
         ("#a57939", 'path d="M22 14C18 10 11 11 8 14C5 16 4 19 6 21C9 23 16 23 20 21z"'),
         ("#a57939", 'path d="M21 14C23 8 28 6 31 6C30 10 27 14 22 17z"'),
         ("#ffffff", 'circle cx="36" cy="32" r="1.4"'), ("#ffffff", 'circle cx="44" cy="31" r="1.4"'),
         ("#ffffff", 'circle cx="40" cy="37" r="1.4"'), ("#ffffff", 'circle cx="51" cy="34" r="1.4"'),
         ("#3f3f3f", 'circle cx="6" cy="18" r="1.6"')],
        'path d="M14 15.5h0"|path d="M24 10l4-2"'),
    "round cutting board": _art(  # a round wooden chopping board seen from above and in front, a hole in its handle
        [("#a57939", 'ellipse cx="34" cy="36" rx="30" ry="18"'),
         ("#a57939", 'path d="M63.5 32h3.5c2 0 3 1 3 3v3c0 2-1 3-3 3h-4z"')],
        'circle cx="66.5" cy="36.5" r="1.2"|path d="M18 30c4-3 10-4 14-4M36 46c6 0 12-2 16-5M24 38c6-2 14-3 20-2"|'
        'path d="M4 36v4c0 10 13 18 30 18s30-8 30-18v-4"',
        fills=(("#6a462f", 'path d="M4 36v4c0 10 13 18 30 18s30-8 30-18v-4z"'),)),
    "striped flag": _art(  # a rectangular flag of three stripes waving from a tall pole with a gold knob
        [("#9b9b9a", 'path d="M12 8h4v56h-4z"'), ("#f1b31c", 'circle cx="14" cy="6" r="3"'),
         ("#d22f27", 'path d="M16 10C26 6 34 14 44 12S58 8 66 10V20C58 18 54 22 44 22S26 16 16 20z"'),
         ("#ffffff", 'path d="M16 20C26 16 34 24 44 22S58 18 66 20V30C58 28 54 32 44 32S26 26 16 30z"'),
         ("#1e50a0", 'path d="M16 30C26 26 34 34 44 32S58 28 66 30V40C58 38 54 42 44 42S26 36 16 40z"')]),
})

# Third pictures, round thirds8: another kind or view of labels that had two (issue 12: "replace the X" twice
# shows three different pictures). _t8_over lays colour-only marks (a baseball's red stitches, a camera's rainbow
# stripe) on top of a picture's colour, inside an outline the line layer already draws, so they need no pen line.
def _t8_over(art: tuple[str, str], marks: list[tuple[str, str]]) -> tuple[str, str]:
    col, lin = art
    return col + "".join(f"<{el} {paint}/>" for paint, el in marks), lin


def _t8_stitches(points: list[tuple[float, float]], gap: float, length: float) -> list[tuple[str, str]]:
    """A baseball's red stitches along a seam (a polyline): short strokes slanting across it every ``gap`` units,
    leaning back along the seam on both sides, so they read as the V of a baseball's stitching."""
    along = [0.0]
    for (x0, y0), (x1, y1) in zip(points, points[1:], strict=False):
        along.append(along[-1] + math.hypot(x1 - x0, y1 - y0))
    marks, d = [], gap / 2
    while d < along[-1]:
        i = max(k for k in range(len(points) - 1) if along[k] <= d)
        t = (d - along[i]) / (along[i + 1] - along[i])
        (x0, y0), (x1, y1) = points[i], points[i + 1]
        x, y = x0 + t * (x1 - x0), y0 + t * (y1 - y0)
        n = math.hypot(x1 - x0, y1 - y0)
        tx, ty = (x1 - x0) / n, (y1 - y0) / n
        for side in (1, -1):
            nx, ny = -ty * side, tx * side
            ax, ay = x + 1.2 * nx, y + 1.2 * ny
            bx, by = ax + length * (0.8 * nx - 0.6 * tx), ay + length * (0.8 * ny - 0.6 * ty)
            marks.append(('fill="none" stroke="#d22f27" stroke-width="1.4" stroke-linecap="round"',
                          f'path d="M{_num(ax)} {_num(ay)}L{_num(bx)} {_num(by)}"'))
        d += gap
    return marks


def _t8_open_limb(points: list[tuple[float, float]], width: float) -> str:
    """_limb's outline without its round end at the first point: the limb's top, hidden under the body it hangs
    from (the first point on the body's edge), is not drawn."""
    closed = _limb(points, width)
    return closed[:closed.rfind(" A")] + '"'


#: the crawling baby's limbs, behind first: (colour, polyline from under the body to the hand or foot, width)
_T8_BABY_LIMBS = (
    ("#e6c4a0", [(32, 47), (32, 54), (31, 60)], 5.5), ("#e6c4a0", [(44, 47), (43, 58), (46, 60.5)], 6),
    ("#fadcbc", [(26, 46.5), (24, 53), (23, 60)], 6), ("#fadcbc", [(52, 49), (51, 58), (64, 61)], 7),
)


def _t8_turned(points: list[tuple[float, float]], about: tuple[float, float], deg: float) -> list[tuple[float, float]]:
    """The points turned ``deg`` degrees about a point (negative: anticlockwise as the picture shows it)."""
    a, (ox, oy) = math.radians(deg), about
    return [(ox + (x - ox) * math.cos(a) - (y - oy) * math.sin(a), oy + (x - ox) * math.sin(a) + (y - oy) * math.cos(a))
            for x, y in points]


def _t8_left_of(poly: list[tuple[float, float]], a: tuple[float, float], b: tuple[float, float]) -> str:
    """The part of a convex polygon on the left of the line from a to b (upwards: the picture's left), as a closed
    path: what shows of a sheet behind another whose edge that line is, so the pen draws no hidden edge."""
    def side(p: tuple[float, float]) -> float:
        return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0])
    out = []
    for p, q in zip(poly, poly[1:] + poly[:1], strict=False):
        sp, sq = side(p), side(q)
        if sp <= 0:
            out.append(p)
        if sp * sq < 0:
            t = sp / (sp - sq)
            out.append((p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])))
    return 'path d="M' + "L".join(f"{_num(x)} {_num(y)}" for x, y in out) + 'z"'


#: the fanned papers: a sheet upright, two more behind it fanned out to the left about its bottom left corner
_T8_SHEET = [(24.0, 12.0), (56.0, 12.0), (56.0, 64.0), (24.0, 64.0)]
_T8_MID, _T8_BACK = _t8_turned(_T8_SHEET, (24, 64), -11), _t8_turned(_T8_SHEET, (24, 64), -22)


_T8_SEAMS = (_bezier((8.8, 30.5), (24, 31), (40, 22), (41, 9)), _bezier((31, 63), (32, 50), (46, 41), (62, 45)))

SKETCHBOT_SVGS.update({
    "turned baseball": _t8_over(_art(  # a baseball turned so its two seams curve round the upper left and the lower
        # right of its face (OpenMoji's shows them at the sides), off-white leather, red stitches along each seam
        [("#f4f1e8", 'circle cx="36" cy="36" r="28"')],
        "|".join('path d="M' + "L".join(f"{_num(x)} {_num(y)}" for x, y in seam) + '"' for seam in _T8_SEAMS)),
        [m for seam in _T8_SEAMS for m in _t8_stitches(seam, 4.2, 2.6)]),
    "vintage microphone": _art(  # a chrome broadcast microphone of the fifties: a tall ribbed capsule held in a yoke
        # on a short stem and a round desk base (chunky: the thin microphone on a stand hid nothing behind it)
        [("#9b9b9a", 'path d="M33 46h6v12h-6z"'),
         ("#3f3f3f", 'path d="M20 62c0-3 7-5 16-5s16 2 16 5-7 4-16 4-16-1-16-4z"'),
         ("#d0cfce", 'path d="M24 12C24 6 30 4 36 4S48 6 48 12V36C48 42 42 44 36 44S24 42 24 36z"'),
         ("#9b9b9a", 'path d="M20 30h4v6c0 5 5 8 12 8s12-3 12-8v-6h4v6c0 8-7 12-16 12S20 44 20 36z"')],
        'path d="M36 6V42"|path d="M26 12H46M25 18H47M25 24H47M25 30H47"|circle cx="22" cy="33" r="1"|'
        'circle cx="50" cy="33" r="1"'),
    "crawling baby": _art(  # a baby crawling on hands and knees, seen from the side, head up on the left: a big
        # head, a blue romper, a white nappy on its bottom, its lower legs flat on the ground behind; the limbs hang
        # from under the body, so their tops are under it and not drawn
        [("#92d3f5", 'path d="M23 37C25 33 32 29 40 29C45 29.5 49 30.5 51 31.5C48 36 47 42 48 48H30'
                     'C24 48 21 42 23 37z"'),
         ("#ffffff", 'path d="M50 31C56 31 61 35 61 41S57 50 51 50C48 50 46.5 46 47.5 42C47.5 37 48.5 33.5 50 31z"'),
         ("#fadcbc", 'circle cx="15" cy="27" r="11"')],
        'path d="M16 16c-2-3 1-5 3-3"|circle cx="9" cy="25.5" r="0.6"|path d="M6 31.5c1.5 1.2 3.5 1.2 5 0"|'
        'path d="M20 25c-1 2 0 4 2 4"|'
        + "|".join(_t8_open_limb(pts, w) for _, pts, w in _T8_BABY_LIMBS),
        fills=tuple((c, _limb(pts, w)) for c, pts, w in _T8_BABY_LIMBS)),
    "instant camera": _t8_over(_art(  # an instant camera from the front: a boxy white body, a black top with its
        # flash, a big lens, a rainbow stripe down the front and the slot its photos come out of (a photo sticking
        # out underneath was left out: the camera stood on it)
        [("#ffffff", 'rect x="8" y="16" width="56" height="40" rx="5"'),
         ("#3f3f3f", 'path d="M12 16V11c0-2 1-3 3-3h42c2 0 3 1 3 3v5z"'),
         ("#fcea2b", 'rect x="44" y="10" width="11" height="4" rx="1"'),
         ("#3f3f3f", 'circle cx="28" cy="36" r="12"'), ("#61b2e4", 'circle cx="28" cy="36" r="6.5"')],
        'path d="M14 50H42"|path d="M24.5 33c1-2 2.5-3 4.5-3"'),
        [('fill="#d22f27"', 'rect x="46" y="17" width="2.4" height="38"'),
         ('fill="#f4aa41"', 'rect x="48.4" y="17" width="2.4" height="38"'),
         ('fill="#fcea2b"', 'rect x="50.8" y="17" width="2.4" height="38"'),
         ('fill="#5c9e31"', 'rect x="53.2" y="17" width="2.4" height="38"'),
         ('fill="#1e50a0"', 'rect x="55.6" y="17" width="2.4" height="38"')]),
    "fanned papers": _art(  # three sheets of paper fanned out, the front one written on, its corner turned down
        [("#d0cfce", _t8_left_of(_T8_BACK, _T8_MID[3], _T8_MID[0])),
         ("#f1f1f1", _t8_left_of(_T8_MID, _T8_SHEET[3], _T8_SHEET[0])),
         ("#ffffff", 'path d="M24 12H48L56 20V64H24z"'), ("#d0cfce", 'path d="M48 12V20H56z"')],
        'path d="M29 22H43M29 28H51M29 34H51M29 40H51M29 46H51M29 52H44"'),
    "open newspaper": _art(  # a newspaper held open, a spread of two pages of newsprint: a headline across the top
        # of each, three narrow columns of print and a photograph
        [("#f1f1f1", 'path d="M36 14C28 11 16 11 5 13V59C16 57 28 57 36 60z"'),
         ("#f1f1f1", 'path d="M36 14C44 11 56 11 67 13V59C56 57 44 57 36 60z"'),
         ("#92d3f5", 'rect x="40" y="25" width="15" height="12"'),
         ("#3f3f3f", 'rect x="8" y="16" width="25" height="5"'),
         ("#3f3f3f", 'rect x="39" y="16" width="25" height="5"')],
        'path d="' + "".join(f"M{x} {y}h5" for x in (8, 18, 28) for y in range(26, 55, 4))
        + "".join(f"M{x} {y}h5" for x in (39, 49, 59) for y in range(41, 55, 4))
        + "".join(f"M59 {y}h5" for y in range(26, 38, 4)) + '"'),
    "white mantel fireplace": _art(  # a white painted mantelpiece round an arched black grate, a log fire in it,
        # on a grey stone hearth
        [("#9b9b9a", 'rect x="4" y="61" width="64" height="5"'),
         ("#ffffff", 'path d="M10 19H62V61H10z"'), ("#ffffff", 'rect x="6" y="13" width="60" height="6"'),
         ("#3f3f3f", 'path d="M21 61V39A15 15 0 0 1 51 39V61z"'),
         ("#f4aa41", 'path d="M27 56C25 49 29 45 31 40C32 44 34 45 35 41C36 36 39 34 40 31C42 36 46 40 46 46'
                     'C47 50 46 54 45 56z"'),
         ("#fcea2b", 'path d="M31 56C30 52 33 49 34 46C35 49 37 49 38 46C40 48 42 51 41 56z"'),
         ("#6a462f", 'path d="M25 56L47 54C49 54 49 58 47 58L25 60C23 60 23 56 25 56z"')],
        'path d="M14 23V57M58 23V57"'),
    "aviator sunglasses": _t8_over(_art(  # aviator sunglasses from the front: teardrop lenses dark green in thin
        # gold rims (the lenses laid in them as colour: one pen line round each rim), a double bridge and the
        # hinges of the arms
        [("#f1b31c", 'rect x="2" y="20.5" width="6" height="3" rx="1"'),
         ("#f1b31c", 'rect x="64" y="20.5" width="6" height="3" rx="1"'),
         ("#f1b31c", 'rect x="29" y="17.5" width="14" height="2.6" rx="1.3"'),
         ("#f1b31c", _limb([(31, 26), (36, 23.5), (41, 26)], 2.4)),
         ("#f1b31c", 'path d="M5 23C5 19 9 18 19 18C28 18 33 19 33 24C33 33 30 43 21.5 43C11 43 5 33 5 23z"'),
         ("#f1b31c", 'path d="M67 23C67 19 63 18 53 18C44 18 39 19 39 24C39 33 42 43 50.5 43C61 43 67 33 67 23z"')]),
        [('fill="#4c5d40"', 'path d="M7.5 23.5C7.5 21 11 20.5 19 20.5C27 20.5 30.5 21.2 30.5 24.5C30.5 32 28 40.5 '
                            '21.5 40.5C12.5 40.5 7.5 32 7.5 23.5z"'),
         ('fill="#4c5d40"', 'path d="M64.5 23.5C64.5 21 61 20.5 53 20.5C45 20.5 41.5 21.2 41.5 24.5C41.5 32 44 40.5 '
                            '50.5 40.5C59.5 40.5 64.5 32 64.5 23.5z"'),
         ('fill="#9b9b9a"', 'path d="M11 25C12 23 15 22.5 18 22.5C15 24 13 27 12.5 30z"'),
         ('fill="#9b9b9a"', 'path d="M45 25C46 23 49 22.5 52 22.5C49 24 47 27 46.5 30z"')]),
    "gift bag": _art(  # a gift bag from the front: red, white tissue paper heaped out of its top, two cord handles
        # and a gold bow
        [("#ffffff", 'path d="M18 26L21 15L27 22L33 13L38 20L45 12L48 21L55 16L54 26z"'),
         ("#3f3f3f", _limb(_bezier((24, 27), (23, 8), (35, 6), (34, 25), n=8), 2.2)),
         ("#3f3f3f", _limb(_bezier((38, 27), (37, 8), (49, 6), (48, 25), n=8), 2.2)),
         ("#d22f27", 'path d="M16 26H56L58 64H14z"'),
         ("#f1b31c", 'path d="M36 42L27 37V47z"'), ("#f1b31c", 'path d="M36 42L45 37V47z"'),
         ("#f1b31c", 'circle cx="36" cy="42" r="2.5"')],
        'path d="M16 31H56"'),
    "cone with a lamp": _art(  # a road works traffic cone on its square base, one white band, a yellow warning lamp
        # clipped to its top
        [("#3f3f3f", 'path d="M10 59H62V65H10z"'), ("#e27022", 'path d="M22 59L31 20H41L50 59z"'),
         ("#ffffff", 'path d="M26.4 40H45.6L47.9 50H24.1z"'), ("#3f3f3f", 'path d="M31 15H41V20H31z"'),
         ("#fcea2b", 'path d="M29 15C29 8 32 5 36 5S43 8 43 15z"')],
        'path d="M33 9c1-1.5 2-2 3.5-2"'),
    "bicycle helmet": _art(  # a cycling helmet from the side, its peak on the left: a red shell with long vents,
        # a dark liner along its rim and the chin strap hanging below
        [("#3f3f3f", _limb([(25, 45), (33, 57)], 2.4)), ("#3f3f3f", _limb([(33, 57), (45, 45)], 2.4)),
         ("#9b9b9a", 'rect x="30.5" y="55" width="5" height="4" rx="1"'),
         ("#3f3f3f", 'path d="M12 40H62V45C62 46 61 47 60 47H14C13 47 12 46 12 45z"'),
         ("#d22f27", 'path d="M10 40C10 24 24 12 42 12C56 12 66 22 66 35C66 39 64 41 61 41H13C11 41 10 41 10 40z"'),
         ("#3f3f3f", 'path d="M4 37L14 32L16 38C12 40 8 41 5 41C3 41 3 38 4 37z"'),
         ("#3f3f3f", 'path d="M20 24C25 19 31 16.5 37 16L37 21C32 21.5 27 24 24 27z"'),
         ("#3f3f3f", 'path d="M42 16C50 16.5 56 20 59 25L55 27C52 23 47 21 42 21z"'),
         ("#3f3f3f", 'path d="M28 31C32 27 38 25.5 44 26L44 31C39 31 34 32 31 34z"'),
         ("#ffffff", 'path d="M47 29C52 29.5 56 31.5 59 35H53C51 33 49 32 47 32z"')]),
    "snowman with a scarf": _t8_over(_art(  # a snowman of three balls of snow in a red bobble hat and a long red
        # scarf, a carrot nose, twig arms; coal eyes and buttons (black dots, no outline to draw round them)
        [("#6a462f", _limb([(27, 36), (18, 31), (12, 26)], 3)), ("#6a462f", _limb([(45, 36), (54, 31), (60, 26)], 3)),
         ("#ffffff", 'circle cx="36" cy="55" r="12"'), ("#ffffff", 'circle cx="36" cy="34.5" r="9.5"'),
         ("#ffffff", 'circle cx="36" cy="18" r="8"'),
         ("#d22f27", 'path d="M28.5 14C28 7 31 4 36 4S44 7 43.5 14C39 12.5 33 12.5 28.5 14z"'),
         ("#ffffff", 'circle cx="36" cy="3.5" r="2.5"'),
         ("#d22f27", 'path d="M28 24.5C33 26.5 39 26.5 44 24.5L45 27.5L43.2 28.2L44.5 42L39.5 41.5L38.6 29.3'
                     'C34 29.7 30 29 27 27.5z"'),
         ("#f4aa41", 'path d="M36 19.5L29 21.5L36 22.5z"')]),
        [('fill="#000"', 'circle cx="33" cy="17" r="1.6"'), ('fill="#000"', 'circle cx="39" cy="17" r="1.6"'),
         ('fill="#000"', 'circle cx="36" cy="35" r="1.8"'), ('fill="#000"', 'circle cx="36" cy="50" r="1.8"'),
         ('fill="#000"', 'circle cx="36" cy="57" r="1.8"')]),
    "wheelie bin": _art(  # a green wheelie bin from the side: a tapering body, its lid shut, the handle at the back
        # and a big wheel under it
        [("#5c9e31", 'path d="M16 17H56L52 61H20z"'),
         ("#3f7c29", 'path d="M11 12H59C60 12 61 13 61 14V18H11z"'),
         ("#3f3f3f", 'path d="M59 11H63C64 11 65 12 65 13V24H61V14H59z"'),
         ("#3f3f3f", 'circle cx="52" cy="60" r="6"'), ("#9b9b9a", 'circle cx="52" cy="60" r="2"')],
        'path d="M24 24V54M30 24V54"'),
})


# --- third pictures, round thirds9: animals that had two, another pose or kind of each (head on the left as the
# label's others where they are seen in profile: FACING) ---------------------------------------------------------
SKETCHBOT_SVGS.update({
    "lying lion": _art(  # a lion lying down, head up on the left in its mane, paws out in front, tufted tail
        [("#f1b31c", _limb(_bezier((58, 53), (64, 57), (69, 55), (68, 47)), 3)),
         ("#a57939", 'circle cx="68" cy="45.5" r="3"'),
         ("#f1b31c", 'path d="M24 42C26 34 38 32 48 33C58 34 64 40 64 47C64 53 60 56 54 56H28C23 56 22 48 24 42z"'),
         ("#f1b31c", _limb([(32, 52), (9, 53)], 5.5)),
         ("#a57939", _frilled_ellipse(21, 28, 11.5, 12.5, 8, 0.16)),
         ("#f1b31c", 'circle cx="19.5" cy="29" r="7.5"')],
        'path d="M16.5 27h0M22.5 27h0"|path d="M18 30.5h3l-1.5 1.5z"|'
        'path d="M19.5 32c-1 1.5-2.5 1.5-3.5 1M19.5 32c1 1.5 2.5 1.5 3.5 1"|path d="M11 50.5v5M15 50.5v5"|'
        'path d="M48 56C46 50 50 45 56 44"'),
    "howling wolf": _art(  # a grey wolf sitting, its head thrown back on the left, howling
        [("#9b9b9a", _limb(_bezier((52, 59), (58, 63), (66, 63), (69, 57)), 5)),
         ("#9b9b9a", 'path d="M8 4C12 4 15 6 17 8C19 7 21 7 22.5 8L26 1.5L28.5 12C31 16 34 22 37 30C44 34 56 44 58 54'
                     'C59 60 56 62 50 62H30C27 62 26 58 26 54L25 36C24 30 21 25 17 20C14 16 10 11 8 7z"'),
         ("#d0cfce", 'path d="M17 20C22 25 25 30 26 36V48C28 40 29 33 27 26C25 23 21 21 17 20z"'),
         ("#9b9b9a", 'ellipse cx="49" cy="54" rx="9" ry="8"'),
         ("#9b9b9a", 'path d="M27 42h5v20h-5zM33 44h5v18h-5z"'),
         ("#9b9b9a", 'ellipse cx="44" cy="61" rx="6" ry="2"')],
        'path d="M20 11h0"|path d="M25 9l1-4"|path d="M8.5 5.5L15 11"'),
    "sitting fox": _art(  # a fox sitting, pointed snout on the left, ears up, white chest, its tail round its feet
        [("#f4aa41", 'path d="M8 26L19 19L22 9L28 17C33 20 36 26 38 32C46 38 56 46 56 55C56 60 53 62 48 62H31'
                     'C28 62 27 59 27 55L26 38C24 33 20 30 16 29z"'),
         ("#ffffff", 'path d="M8 26L16 29C21 31 25 34 26 40V52C23 46 21 40 16 34z"'),
         ("#3f3f3f", 'path d="M28 46h4v11.5h-4zM34 48h4v9.5h-4z"'),
         ("#f4aa41", 'path d="M50 50C62 50 66 64 54 65H22C16 65 12 63 12 60C12 57 16 56 22 56H44C48 56 50 53 50 50z"'),
         ("#ffffff", 'path d="M22 56C16 56 12 57 12 60C12 63 16 65 22 65C20 62 20 59 22 56z"')],
        'path d="M19 22h0"|path d="M8.5 26.2h0"'),
    "frog on a lily pad": _art(  # a green frog sitting in profile on a lily pad, head on the left, its eye bulging
        [("#5c9e31", 'path d="M36 54C52 54 66 57 66 60.5S52 67 36 67S6 64 6 60.5C6 57.5 16 55 28 54.3L34 60z"'),
         ("#b1cc33", 'path d="M8 46C8 40 14 34 22 33C30 32 42 34 50 38C56 41 58 48 56 53C54 57 48 58 42 58H22'
                     'C14 58 8 52 8 46z"'),
         ("#b1cc33", _limb([(21, 50), (17, 58)], 4.5)),
         ("#b1cc33", 'path d="M40 48C44 42 54 42 58 48C60 52 58 57 52 58H42C38 56 38 51 40 48z"'),
         ("#b1cc33", _limb([(46, 58.5), (31, 58.5)], 3.5)),
         ("#ffffff", 'circle cx="21" cy="32" r="5"'), ("#000000", 'circle cx="20" cy="32" r="1.6"')],
        'path d="M9 47C14 49 20 48 25 45"'),
    "emperor penguin": _art(  # an emperor penguin in profile, beak on the left: black back, white front, gold patch
        [("#f4aa41", 'ellipse cx="28" cy="63" rx="6" ry="2"'), ("#f4aa41", 'ellipse cx="40" cy="63" rx="6" ry="2"'),
         ("#3f3f3f", 'path d="M30 9C37 9 42 14 44 24C48 34 52 46 48 56C46 61 40 63 34 63C26 63 21 57 21 47'
                     'C21 38 24 31 22 24C21 15 24 10 30 9z"'),
         ("#ffffff", 'path d="M24 27C29 32 32 42 32 50C32 56 31 60 34 63C26 63 21 57 21 47C21 38 24 32 24 27z"'),
         ("#f1b31c", 'path d="M24 21C28 21 31 24 31 28C29 30 26 30 24 27z"'),
         ("#3f3f3f", 'path d="M23 16L11 21L23 20.5z"'),
         ("#3f3f3f", _limb([(41, 31), (47, 49)], 5))],
        'path d="M27 14.5h0"|path d="M20 19.5l3-.3"'),
    "barn owl": _art(  # a barn owl standing, seen from the front: a white heart-shaped face, buff wings, grey talons
        [("#debb90", 'path d="M36 6C46 6 51 13 51 22C51 26 50 28 49 30C53 36 53 50 47 59H25C19 50 19 36 23 30'
                     'C22 28 21 26 21 22C21 13 26 6 36 6z"'),
         ("#ffffff", 'ellipse cx="36" cy="46" rx="9" ry="12.5"'),
         ("#debb90", 'path d="M22 32C17 40 18 52 25 59C30 57 30 52 29 46C28 40 26 35 22 32z"'),
         ("#debb90", 'path d="M50 32C55 40 54 52 47 59C42 57 42 52 43 46C44 40 46 35 50 32z"'),
         ("#9b9b9a", 'path d="M30 58h4l1 4h-6zM38 58h4l1 4h-6z"'),
         ("#ffffff", 'path d="M36 14C32 9 23 10 23 18C23 26 30 31 36 35C42 31 49 26 49 18C49 10 40 9 36 14z"'),
         ("#000000", 'circle cx="31" cy="20" r="2.3"'), ("#000000", 'circle cx="41" cy="20" r="2.3"')],
        'path d="M36 23l-1.5 4h3z"|path d="M33 43h0M39 43h0M36 47h0M33 51h0M39 51h0"'),
    "turtle from above": _art(  # a sea turtle seen from above, swimming: a green shell of plates, four flippers
        [("#b1cc33", 'path d="M24.5 28C18 21 11 17 5 19C6 26 13 32 21.5 35.5z"'),
         ("#b1cc33", 'path d="M47.5 28C54 21 61 17 67 19C66 26 59 32 50.5 35.5z"'),
         ("#b1cc33", 'path d="M24.5 50.5C20 53 18 57 17 62C22 63 27 60 29 55.5z"'),
         ("#b1cc33", 'path d="M47.5 50.5C52 53 54 57 55 62C50 63 45 60 43 55.5z"'),
         ("#b1cc33", 'path d="M33.5 56.5l2.5 8.5 2.5-8.5z"'),
         ("#b1cc33", 'ellipse cx="36" cy="14" rx="6" ry="7.5"'),
         ("#5c9e31", 'ellipse cx="36" cy="39" rx="15" ry="18"')],
        'path d="M33.5 12h0M38.5 12h0"|path d="M36 31l6 4v7l-6 4-6-4v-7z"|'
        'path d="M36 31V21.5M42 35l7-6M42 42l7 6M36 46v10.5M30 42l-7 6M30 35l-7-6"'),
    "coiled cobra": _art(  # a cobra coiled on the ground, raised, its hood spread, seen from the front
        [("#a57939", _limb([(12, 60), (60, 60)], 8)), ("#a57939", _limb([(18, 52), (54, 52)], 8)),
         ("#a57939", _limb([(24, 44), (48, 44)], 8)),
         ("#a57939", 'path d="M32.5 41V35.5h7V41z"'),
         ("#a57939", 'path d="M36 9C44 9 49 17 49 25C49 31 42 35 39.5 36.5H32.5C30 35 23 31 23 25C23 17 28 9 36 9z"'),
         ("#f4aa41", 'path d="M33 22C33 28 33.5 32 34 36.5H38C38.5 32 39 28 39 22z"'),
         ("#a57939", 'ellipse cx="36" cy="14" rx="5.5" ry="5"'),
         ("#d22f27", 'path d="M35.3 18.5h1.4v3.5l1.8 2.2-.9.6L36 22.9l-1.6 1.9-.9-.6 1.8-2.2z"')],
        'path d="M33.5 13.5h0M38.5 13.5h0"|path d="M33.5 27h5M33.8 31.5h4.4"'),
    "upright dolphin": _art(  # a grey dolphin upright, walking on its tail, beak up on the left: a white belly
        [("#9b9b9a", 'path d="M14 12C18 9 22 8 26 7C34 6 40 12 42 20C44 30 44 42 40 52L38 58L46 63.5L44.5 66L36.5 61.5'
                     'L28.5 66L27 63.5L34.5 58C33 48 30 38 28 28C26 22 22 18 16 16z"'),
         ("#ffffff", 'path d="M16 16C22 18 26 22 28 28C30 36 32 46 34.5 57C30 48 26 38 24 30C22 24 19.5 20 16 16z"'),
         ("#9b9b9a", 'path d="M36 31L33 44L40 37z"')],
        'path d="M42.3 25.5L52 21L43.6 33"|path d="M21.5 12h0"|path d="M14.5 13.5C17 15 19 15.5 21 15"',
        fills=(("#9b9b9a", 'path d="M42 25.5L52 21L43.5 33z"'),)),
    "hammerhead shark": _art(  # a hammerhead shark seen from above: its hammer of a head, eyes at the ends, fins
        [("#9b9b9a", 'path d="M35 58C36 62 40 66 46 68C42 64 39 60 37.5 57z"'),
         ("#9b9b9a", 'path d="M29.8 27C24 31 18 37 15 43C22 41 27 38 29.2 36z"'),
         ("#9b9b9a", 'path d="M42.2 27C48 31 54 37 57 43C50 41 45 38 42.8 36z"'),
         ("#9b9b9a", 'path d="M31 46C28 48 26 51 25 54C28 53 30 51 31.5 50z"'),
         ("#9b9b9a", 'path d="M41 46C44 48 46 51 47 54C44 53 42 51 40.5 50z"'),
         ("#9b9b9a", 'path d="M31 15C29 24 28 34 30 44C31 52 34 58 36 62C38 58 41 52 42 44C44 34 43 24 41 15z"'),
         ("#9b9b9a", 'path d="M14 10C14 7 58 7 58 10V14C58 16 44 16 40 17H32C28 16 14 16 14 14z"')],
        'path d="M16.5 12h0M55.5 12h0"|path d="M36 25v12"'),
    "seal pup": _art(  # a white harp seal pup lying on its front, head on the left looking out: big black eyes
        [("#d0cfce", 'path d="M56 47L69 40L66.5 48L70 55H57z"'),
         ("#ffffff", 'path d="M11 45C8 40 9 33 13 30C17 27 24 27 28 30C36 29 48 33 55 40C59 44 60 48 59 51'
                     'C58 53.5 57 54 54 54H24C18 54 13 50 11 45z"'),
         ("#d0cfce", 'path d="M32 47C30 51 27 55 22 56C27 58 33 56 36 52z"'),
         ("#000000", 'circle cx="15" cy="35.5" r="1.6"'), ("#000000", 'circle cx="22" cy="35.5" r="1.6"'),
         ("#3f3f3f", 'path d="M17 39h3l-1.5 1.8z"')],
        'path d="M18.5 41v1.5M18.5 42.5c-1 1-2.5 1-3 .3M18.5 42.5c1 1 2.5 1 3 .3"|path d="M13 40.5h0M24 40.5h0"|'
        'path d="M27 31C29 35 29 40 27 44"'),
    "kangaroo with a joey": _art(  # a kangaroo standing, seen from the front, a joey looking out of her pouch
        [("#c19a65", 'ellipse cx="24" cy="63" rx="9" ry="3"'), ("#c19a65", 'ellipse cx="48" cy="63" rx="9" ry="3"'),
         ("#c19a65", 'path d="M36 23C45 23 50 32 52 42C54 52 52 62 45 62H27C20 62 18 52 20 42C22 32 27 23 36 23z"'),
         ("#debb90", 'ellipse cx="36" cy="47" rx="8.5" ry="11"'),
         ("#c19a65", 'path d="M31.6 46.2A4.6 4.6 0 1 1 40.4 46.2z"'),
         ("#debb90", 'path d="M28 45C32 47 40 47 44 45C44 54 41 58 36 58C31 58 28 54 28 45z"'),
         ("#c19a65", _limb([(30, 33), (29.5, 37)], 4)), ("#c19a65", _limb([(42, 33), (42.5, 37)], 4)),
         ("#c19a65", 'ellipse cx="30.5" cy="7" rx="2.6" ry="6"'),
         ("#c19a65", 'ellipse cx="41.5" cy="7" rx="2.6" ry="6"'),
         ("#c19a65", 'ellipse cx="36" cy="16" rx="7" ry="8"'), ("#debb90", 'ellipse cx="36" cy="20" rx="4" ry="3.5"')],
        'path d="M33 14h0M39 14h0"|path d="M35 18.5h2"|path d="M36 43.5h0"'),
    "hippo from the front": _art(  # a grey hippopotamus seen from the front: a broad muzzle, small ears, stout legs
        [("#9b9b9a", 'path d="M22 54.5h9v8h-9zM41 54.5h9v8h-9z"'),
         ("#9b9b9a", 'ellipse cx="24.5" cy="15" rx="3" ry="3.5"'),
         ("#9b9b9a", 'ellipse cx="47.5" cy="15" rx="3" ry="3.5"'),
         ("#9b9b9a", 'path d="M24 22C24 14 48 14 48 22V30C54 32 56 38 54 44C52 50 44 53 36 53S20 50 18 44'
                     'C16 38 18 32 24 30z"'),
         ("#d0cfce", 'path d="M21 41C21 37 27 35 36 35S51 37 51 41C51 46 45 50 36 50S21 46 21 41z"')],
        'path d="M30 23h0M42 23h0"|path d="M31 40h0M41 40h0"|path d="M24 45C30 47 42 47 48 45"|'
        'path d="M19 36C14 40 14 50 18 54C22 57.5 50 57.5 54 54C58 50 58 40 53 36"',
        fills=(("#9b9b9a", 'path d="M19 36C14 40 14 50 18 54C22 57.5 50 57.5 54 54C58 50 58 40 53 36z"'),)),
    # a leopard sitting, seen from the front, its tail curled beside its paws; its cream chest and its rosettes are
    # colour alone, inside its outline
    "sitting leopard": tuple(layer + extra for layer, extra in zip(_art(
        [("#f1b31c", _limb(_bezier((48, 60), (56, 62), (61, 57), (59, 49)), 5)),
         ("#f1b31c", 'path d="M36 28C44 28 48 38 50 48C52 56 50 62 44 62H28C22 62 20 56 22 48C24 38 28 28 36 28z"'),
         ("#f1b31c", 'ellipse cx="31" cy="61" rx="4.5" ry="2.5"'),
         ("#f1b31c", 'ellipse cx="41" cy="61" rx="4.5" ry="2.5"'),
         ("#f1b31c", 'path d="M27 17L26 6L34 11z"'), ("#f1b31c", 'path d="M45 17L46 6L38 11z"'),
         ("#f1b31c", 'circle cx="36" cy="20" r="10.5"'), ("#fadcbc", 'ellipse cx="36" cy="25.5" rx="5" ry="3.5"')],
        'path d="M32 19h0M40 19h0"|path d="M34.5 23.5h3l-1.5 1.5z"|path d="M31 48v10.5M41 48v10.5"'), (
        '<ellipse cx="36" cy="42" rx="6" ry="8" fill="#fadcbc"/>'
        + "".join(f'<circle cx="{x}" cy="{y}" r="1.3" fill="#6a462f"/>' for x, y in (
            (30, 14.5), (42, 14.5), (36, 12), (27, 20), (45, 20), (25.5, 50), (46.5, 50), (26, 56), (46, 56),
            (28, 43), (44, 43), (35, 59.5), (56, 59), (59.5, 53), (24, 45), (48, 45), (30, 35), (42, 35), (24.5, 53),
            (47.5, 53), (29, 25), (43, 25), (33, 15), (39, 15))), ""), strict=True)),
    "jetting octopus": _art(  # a purple octopus jetting through the water, its head up on the right, arms trailing
        [("#b399c8", _limb(_bezier((40, 30), (30, 40), (20, 46), (8, 48)), 5.5)),
         ("#b399c8", _limb(_bezier((42, 32), (34, 44), (26, 52), (14, 58)), 5.5)),
         ("#b399c8", _limb(_bezier((45, 33), (40, 46), (34, 56), (24, 64)), 5.5)),
         ("#b399c8", _limb(_bezier((48, 33), (46, 46), (42, 58), (36, 67)), 5.5)),
         ("#b399c8", 'ellipse cx="52" cy="18" rx="15" ry="11" transform="rotate(-35 52 18)"'),
         ("#ffffff", 'circle cx="45" cy="26" r="3"')],
        'path d="M45 26h0"'),
    "swan with raised wings": _art(  # a white swan, head on the left on its curved neck, its wings raised over its back
        [("#ffffff", 'path d="M10 24L16 21C16 17 20 15 23 16C26 17 26 21 24 24C21 30 22 38 26 42C32 44 40 44 48 44'
                     'C56 44 62 44 66 42C62 54 52 60 40 60C28 60 18 56 16 48C16 44 18 40 18 36C16 30 17 26 18 25'
                     'L16 25z"'),
         ("#f4aa41", 'path d="M16 21L10 24L16.5 25z"'),
         ("#ffffff", 'path d="M30 43C30 30 38 18 50 10C53 16 58 20 65 21C63 25 65 28 69 30C66 33 67 37 65 40'
                     'C61 40 59 43 56 45C48 46 38 45 30 43z"')],
        'path d="M20.5 19.5h0"|path d="M40 41C41 33 45 25 50 17M48 43C50 37 56 31 64 29"'),
    "butterfly with folded wings": _art(  # a butterfly resting, seen from the side, its wings folded up over its back
        [("#e27022", 'path d="M36 46C40 40 50 38 58 42C62 46 58 54 50 54C44 54 40 50 36 46z"'),
         ("#f4aa41", 'path d="M28 46C26 32 32 16 46 8C56 4 62 12 60 22C58 32 48 42 36 46z"'),
         ("#3f3f3f", _limb([(21, 48), (52, 48)], 5)), ("#3f3f3f", 'circle cx="18" cy="47" r="3.5"')],
        'path d="M16.5 44C15 38 12 34 8 32M19 43.5C19.5 37 21 33 24 30"|path d="M8 32h0M24 30h0"|'
        'path d="M32 42C36 32 42 22 52 12M40 45C46 38 52 30 57 20"'),
    # a honeybee seen from above, its wings spread; its black stripes are colour alone, inside its body's outline
    "bee from above": tuple(layer + extra for layer, extra in zip(_art(
        [("#92d3f5", 'ellipse cx="18" cy="28" rx="11" ry="6.5" transform="rotate(-20 18 28)"'),
         ("#92d3f5", 'ellipse cx="54" cy="28" rx="11" ry="6.5" transform="rotate(20 54 28)"'),
         ("#92d3f5", 'ellipse cx="19" cy="38" rx="8" ry="5" transform="rotate(15 19 38)"'),
         ("#92d3f5", 'ellipse cx="53" cy="38" rx="8" ry="5" transform="rotate(-15 53 38)"'),
         ("#3f3f3f", 'path d="M34.5 55L36 60.5L37.5 55z"'),
         ("#fcea2b", 'ellipse cx="36" cy="40" rx="10" ry="16"'), ("#3f3f3f", 'circle cx="36" cy="19" r="5.5"')],
        'path d="M33 15C31 11 28 9 25 9M39 15C41 11 44 9 47 9"'), (
        "".join(f'<path d="{d}" fill="#3f3f3f"/>' for d in (
            "M26.3 36H45.7L46 40H26z", "M26 44H46L45.3 48H26.7z", "M29.4 52H42.6L39.5 55H32.5z")), ""), strict=True)),
    "pond snail": _art(  # a pond snail, head up on the left, two feelers, its tall pointed shell coiled up to the right
        [("#debb90", 'path d="M6 60C6 52 9 44 15 44C20 44 22 48 24 52H60C64 52 66 56 66 60z"'),
         ("#a57939", 'path d="M28 53C24 47 28 41 34 39C32 35 36 29 42 28C41 24 45 20 50 20C50 17 54 15 58 12'
                     'C61 22 61 36 57 46C53 52 43 54 28 53z"')],
        'path d="M12 45L9 36M17 45L19 36"|path d="M9 36h0M19 36h0"|path d="M12 49h0"|'
        'path d="M34 39C40 41 50 41 58 37M42 28C47 30 53 29 59.5 26M50 20C53 21 56 20 59.5 18"'),
})


# --- context backgrounds (viewBox = A4 landscape in mm, 297 x 210): sparse, so they do not drown objects ----
_BG = 'fill="none" stroke="#000" stroke-linecap="round" stroke-width="0.8"'


def _background_svgs() -> dict[str, tuple[str, str]]:
    """context -> (colour fills, line art), both inside a 297 x 210 viewBox."""
    bgs: dict[str, tuple[str, str]] = {}
    # indoor: the floor line with a skirting board, one wall corner
    bgs["indoor"] = (
        '<rect width="297" height="150" fill="#f4ecd8"/><rect y="150" width="297" height="60" fill="#d8c3a0"/>',
        f'<path {_BG} d="M0 150H297"/><path {_BG} d="M0 146H297" stroke-dasharray="0"/>'
        f'<path {_BG} d="M230 0V146"/>',
    )
    # road: two kerbs and a dashed lane marking
    dashes = "".join(f"M{x} 178h14" for x in range(6, 297, 30))
    bgs["road"] = (
        '<rect width="297" height="150" fill="#eaf6fd"/><rect y="150" width="297" height="60" fill="#c9c9c9"/>',
        f'<path {_BG} d="M0 150H297M0 205H297"/><path {_BG} d="{dashes}"/>',
    )
    # city plaza: horizon, tile joints converging to a vanishing point, a far skyline
    tiles = "".join(f"M{148.5 + (x - 148.5) * 0.25:.1f} 140L{x} 210" for x in range(-150, 460, 50))
    rows = "M0 140H297M0 158H297M0 182H297"
    sky = "M0 140V112h22v-20h18v20h16V98h24v42M210 140V104h20V86h18v26h22v28"
    bgs["city plaza"] = (
        '<rect width="297" height="140" fill="#eaf6fd"/><rect y="140" width="297" height="70" fill="#e0d7c6"/>',
        f'<path {_BG} d="{rows}"/><path {_BG} d="{tiles}"/><path {_BG} d="{sky}"/>',
    )
    # rural field: horizon with a low hill and a few grass tufts
    tufts = "".join(f"M{x} {y}l2 -5l2 5l2 -4" for x, y in ((20, 190), (70, 172), (130, 198), (190, 178),
                                                          (250, 195), (275, 165), (100, 160)))
    bgs["rural field"] = (
        '<rect width="297" height="140" fill="#eaf6fd"/><path fill="#b1cc33" d="M0 140C60 128 110 128 160 138'
        'S250 146 297 136V210H0z"/>',
        f'<path {_BG} d="M0 140C60 128 110 128 160 138S250 146 297 136"/><path {_BG} d="{tufts}"/>',
    )
    # sea shore: horizon, two rows of waves, the beach line
    waves = "".join(f"M{x} 150q5 -4 10 0t10 0" for x in range(8, 290, 40))
    waves2 = "".join(f"M{x} 164q5 -4 10 0t10 0" for x in range(28, 290, 40))
    bgs["sea shore"] = (
        '<rect width="297" height="132" fill="#eaf6fd"/><rect y="132" width="297" height="46" fill="#92d3f5"/>'
        '<path fill="#f1e7c7" d="M0 178C80 172 200 184 297 176V210H0z"/>',
        f'<path {_BG} d="M0 132H297"/><path {_BG} d="{waves}{waves2}"/>'
        f'<path {_BG} d="M0 178C80 172 200 184 297 176"/>',
    )
    return bgs


def _svg(view_box: str, body: str) -> str:
    return f'<svg viewBox="{view_box}" xmlns="http://www.w3.org/2000/svg">{body}</svg>\n'


# --- third pictures, round thirds13 (issue 12: "replace the X" twice reaches a third): the boy, the girl and
# the child standing, seen from the front, in sketchbot's line style with the clipart's proportions (a big head,
# a fifth of the height or more); each is layers of closed shapes, each outline drawn where no later one covers
# it (_thirds10_layers), so the pen draws no hidden edge.


def _thirds13_shoes(y: float, colour: str) -> list[tuple[str, list[tuple[float, float]]]]:
    """A pair of shoes seen from the front, their soles on y."""
    return [(colour, _thirds10_rounded(25, y - 4.5, 34.8, y, 2)), (colour, _thirds10_rounded(37.2, y - 4.5, 47, y, 2))]


def _thirds13_arms(sleeve: str, skin: str, cuff: float) -> list[tuple[str, list[tuple[float, float]]]]:
    """Both arms hanging a little away from the body, a sleeve from the shoulder to ``cuff`` (0 to 1 down the
    arm) and the bare arm and hand below it."""
    out = []
    for s in (1, -1):
        sh, el, wr = (36 - s * 8, 25.5), (36 - s * 12.2, 34), (36 - s * 13.4, 41.5)
        pts = [sh, el, wr]
        if cuff < 1:
            out.append((skin, _thirds10_limb(pts, 4.4)))
        k = cuff * 2
        end = el if k <= 1 else (el[0] + (wr[0] - el[0]) * (k - 1), el[1] + (wr[1] - el[1]) * (k - 1))
        if k <= 1:
            end = (sh[0] + (el[0] - sh[0]) * k, sh[1] + (el[1] - sh[1]) * k)
            out.append((sleeve, _thirds10_limb([sh, end], 5.4)))
        else:
            out.append((sleeve, _thirds10_limb([sh, el, end], 5.4)))
        out.append((skin, _thirds10_circle(wr[0], wr[1] + 1.6, 2.7)))
    return out


def _thirds13_mango(scale: float, stone: bool = False) -> list[tuple[float, float]]:
    """The outline of a mango half (kidney-shaped, its back dented in a little, a beak at its lower end, tilted),
    shrunk by ``scale`` about its middle; stone: the long flat stone's outline (an ellipse, ``scale`` its share
    of the mango's length)."""
    rx, ry = (7.5 * scale / 0.7, 28.0 * scale) if stone else (19.0 * scale, 28.0 * scale)
    pts = []
    for k in range(96):
        t = 2 * math.pi * k / 96
        x, y = rx * math.cos(t), ry * math.sin(t)
        if not stone:
            x += 4.5 * scale * math.exp(-((t - math.pi) / 0.55) ** 2)  # the dent along its back
            y += 3.0 * scale * math.exp(-((t - 2.2) / 0.35) ** 2)  # the beak at its lower end
        pts.append(_thirds13_tilted(x, y))
    return pts


def _thirds13_blushed(art: tuple[str, str]) -> tuple[str, str]:
    """The halved mango with the red blush of its skin over the green at its upper end: colour alone, over the
    skin and under the flesh (the skin's outline is the mango's)."""
    col, lin = art
    blush = [p for p in _thirds13_mango(1.0) if p[1] + 0.6 * p[0] < 58]
    cut = col.index("/>", col.index("/>") + 2) + 2
    return col[:cut] + f'<{_thirds10_poly(blush)} fill="#d22f27"/>' + col[cut:], lin


def _thirds13_tilted(x: float, y: float) -> tuple[float, float]:
    """A point of the mango's own frame (its long axis down y) on the page: about its middle, turned 28 degrees."""
    turn = math.radians(28)
    return 36 + x * math.cos(turn) - y * math.sin(turn), 37 + x * math.sin(turn) + y * math.cos(turn)


SKETCHBOT_SVGS.update({
    # a boy in a red hoodie, its hood down round his neck, blue jeans and white trainers; the clipart boy's dark
    # hair and skin
    "boy in a hoodie": _thirds10_layers(
        [("#1e50a0", [(27, 43), (45, 43), (45.6, 63.5), (37.2, 63.5), (36, 50), (34.8, 63.5), (26.4, 63.5)]),
         *_thirds13_shoes(67.5, "#ffffff"),
         *_thirds13_arms("#d22f27", "#b58270", 0.95),
         ("#d22f27", _thirds10_rounded(26.5, 22, 45.5, 46, 4)),
         ("#d22f27", _thirds10_ellipse(36, 22, 10, 4.2)),
         ("#b58270", _thirds10_circle(36, 14, 8.5)),
         ("#1f0f00", [*_thirds10_arc(36, 14, 8.8, 8.8, 175, 365), (42.5, 10.5), (39.5, 12), (36.5, 10),
                      (33.5, 12), (30.5, 10.5), (27.4, 13.5)])],
        'path d="M32.5 15.5h0"|path d="M39.5 15.5h0"|path d="M33 18.8q3 2 6 0"|path d="M33.5 26.5v5"|'
        'path d="M38.5 26.5v5"|path d="M30 40.5h12l-2-5h-8z"'),
    # a girl in a short-sleeved purple dress and red shoes, her long fair hair down to her shoulders; the clipart
    # girl's hair and skin
    "girl in a purple dress": _thirds10_layers(
        [("#e2b49b", _thirds10_limb([(32, 47), (31.6, 62.5)], 4.4)),
         ("#e2b49b", _thirds10_limb([(40, 47), (40.4, 62.5)], 4.4)),
         *_thirds13_shoes(67.5, "#d22f27"),
         *_thirds13_arms("#b399c8", "#e2b49b", 0.3),
         ("#b399c8", [(29, 22), (43, 22), (46.5, 25), (50, 50), (22, 50), (25.5, 25)]),
         ("#edd524", [*_thirds10_arc(36, 14.5, 11, 11, 180, 360), (47.2, 29.5), (45, 31.5), (42.6, 30.5),
                      (41.5, 18), (30.5, 18), (29.4, 30.5), (27, 31.5), (24.8, 29.5)]),
         ("#e2b49b", _thirds10_circle(36, 14.5, 8.3)),
         ("#edd524", [*_thirds10_arc(36, 14.5, 8.6, 8.6, 175, 365), (43, 11.5), (36, 10.2), (29, 11.5),
                      (27.4, 14)])],
        'path d="M32.5 16h0"|path d="M39.5 16h0"|path d="M33 19.3q3 2 6 0"|path d="M25.2 33H46.8"'),
    # a child in a yellow raincoat buttoned down its front, grey trousers and red wellingtons
    "child in a raincoat": _thirds10_layers(
        [("#9b9b9a", [(29.5, 50), (35, 50), (35, 60), (29.5, 60)]),
         ("#9b9b9a", [(37, 50), (42.5, 50), (42.5, 60), (37, 60)]),
         ("#d22f27", _thirds10_rounded(27, 57.5, 35.2, 67.5, 1.5)),
         ("#d22f27", _thirds10_rounded(36.8, 57.5, 45, 67.5, 1.5)),
         *_thirds13_arms("#fcea2b", "#a57939", 0.95),
         ("#fcea2b", [(28.5, 22), (43.5, 22), (46, 24.5), (48, 52), (24, 52), (26, 24.5)]),
         ("#a57939", _thirds10_circle(36, 14, 8.5)),
         ("#1f0f00", [*_thirds10_arc(36, 14, 8.8, 8.8, 175, 365), (44.6, 13), (40, 10.8), (33, 11.2),
                      (27.4, 14.5)])],
        'path d="M32.5 15.5h0"|path d="M39.5 15.5h0"|path d="M33 18.8q3 2 6 0"|path d="M36 23V52"|'
        'path d="M33 23l3 4 3-4"|path d="M33.5 31h0"|path d="M33.5 38h0"|path d="M33.5 45h0"|'
        'path d="M27 43.5h5M40 43.5h5"'),
    # a mango cut in half along its flat stone, lying tilted: the red and green skin round its rim, the orange
    # flesh and the long pale stone with its fibres
    "halved mango": _thirds13_blushed(_thirds10_layers(
        [("#6a462f", _thirds10_limb([(45.5, 9.5), (47.5, 5)], 2.6)),
         ("#5c9e31", _thirds13_mango(1.0)),
         ("#f1b31c", _thirds13_mango(0.8)),
         ("#f1e0a8", _thirds13_mango(0.66, stone=True))],
        "|".join(_thirds10_poly([_thirds13_tilted(x, y) for y in (-a, a)], closed=False)
                 for x, a in ((-2.5, 10), (0, 14), (2.5, 10))))),
    # a skipping rope lying in a loose loop, a light blue cord, its two wooden handles splayed at the bottom
    "skipping rope": _thirds10_layers(
        [("#61b2e4", _thirds10_limb(_bezier((24, 47), (25, 32), (5, 27), (14, 13), (22, 2), (48, 3), (57, 13),
                                            (66, 24), (47, 32), (48, 47), n=14), 6)),
         *(("#a57939", _thirds10_limb([(x0, 48), (x1, 63.5)], 9)) for x0, x1 in ((24, 20), (48, 52))),
         *(("#6a462f", _thirds10_circle(x, 66, 4.2)) for x in (19.4, 52.6))],
        'path d="M21.8 52.5l-1.4 6M50.2 52.5l1.4 6"'),
})
# the round's note, on the boy (which had none), as the earlier rounds' notes on one of their labels
NOTES["boy"] = (
    "third pictures drawn for sketchbot (sb:) for labels that had two (round thirds13), another kind or view of "
    "each: boy (in a red hoodie and jeans), girl (in a purple dress, long fair hair) and child (in a yellow "
    "raincoat and red wellingtons), standing and seen from the front, their seated and lying pictures those of "
    "the boy and the girl; mango (halved along its long flat stone) and rope (a skipping rope). Drawn and left "
    "out, for the rope: a climbing rope hanging from a beam (it read as a bell pull), a length of rope hanging in "
    "an S (it read as a bottle) and a tug-of-war rope (it read as a bone or a wrapped sweet).")


# --- helpers ------------------------------------------------------------------------------------------------


def fetch_openmoji(tmp: Path) -> Path:
    """``npm pack openmoji@17.0.0`` into tmp and unpack it; returns the package folder."""
    subprocess.run(["npm", "pack", f"openmoji@{OPENMOJI_VERSION}", "--pack-destination", str(tmp)], check=True,
                   stdout=subprocess.DEVNULL)
    tgz = next(tmp.glob("openmoji-*.tgz"))
    with tarfile.open(tgz) as tar:
        tar.extractall(tmp, filter="data")
    return tmp / "package"


def _render_alpha(svg_text: str, size: int = 288) -> np.ndarray:
    png = resvg_py.svg_to_bytes(svg_string=svg_text, width=size, height=size)
    return np.asarray(Image.open(io.BytesIO(bytes(png))).convert("RGBA"))[:, :, 3]


def _content_box(svg_texts: list[str], view: float = 72.0) -> list[float]:
    """Tight box [x, y, w, h] in viewBox units around everything drawn in any of the SVGs (+1 unit margin)."""
    size = 288
    alpha = np.maximum.reduce([_render_alpha(t, size) for t in svg_texts])
    ys, xs = np.nonzero(alpha > 8)
    if len(xs) == 0:
        raise ValueError("empty drawing")
    s = view / size
    x0, y0 = max(0.0, xs.min() * s - 1.0), max(0.0, ys.min() * s - 1.0)
    x1, y1 = min(view, (xs.max() + 1) * s + 1.0), min(view, (ys.max() + 1) * s + 1.0)
    return [round(x0, 2), round(y0, 2), round(x1 - x0, 2), round(y1 - y0, 2)]


def _strip_svg(text: str) -> str:
    """Drop XML comments and indentation so the committed files stay small."""
    text = re.sub(r"<!--.*?-->", "", text, flags=re.S)
    return "\n".join(line.strip() for line in text.splitlines() if line.strip()) + "\n"


def abstract_scenes_line_art(rgba: np.ndarray) -> np.ndarray:
    """Derive black line art (RGBA, black on transparent) from a flat-shaded clipart png.

    The clipart has no outlines, so lines = the silhouette's outline plus strong colour edges (Canny on the
    picture composited on white), at 2x the original resolution.
    """
    up = cv2.resize(rgba, (rgba.shape[1] * 2, rgba.shape[0] * 2), interpolation=cv2.INTER_CUBIC)
    alpha = up[:, :, 3].astype(np.float32) / 255.0
    rgb = up[:, :, :3].astype(np.float32) * alpha[:, :, None] + 255.0 * (1.0 - alpha[:, :, None])
    grey = cv2.cvtColor(rgb.astype(np.uint8), cv2.COLOR_RGB2GRAY)
    grey = cv2.GaussianBlur(grey, (3, 3), 0)
    edges = cv2.Canny(grey, 60, 160)
    sil = (up[:, :, 3] > 128).astype(np.uint8) * 255
    outline = cv2.morphologyEx(sil, cv2.MORPH_GRADIENT, np.ones((3, 3), np.uint8))
    lines = np.maximum(edges, outline)
    k = max(2, round(max(up.shape[:2]) / 160))
    lines = cv2.dilate(lines, np.ones((k, k), np.uint8))
    out = np.zeros(up.shape, np.uint8)
    out[:, :, 3] = lines
    return out


def build(source: Path, out: Path, as_dir: Path) -> dict[str, object]:
    with open(source / "data" / "openmoji.csv", encoding="utf-8") as fh:
        rows = {r["hexcode"]: r for r in csv.DictReader(fh)}
    if out.exists():
        shutil.rmtree(out)
    (out / "assets").mkdir(parents=True)
    (out / "backgrounds").mkdir()
    assets: list[dict[str, object]] = []
    labels: dict[str, dict[str, object]] = {}
    seen: dict[str, dict[str, object]] = {}
    for label, (synonyms, tags, _candidates) in CURATION.items():
        labels[label] = {"synonyms": synonyms, "tags": tags, "note": NOTES.get(label)}
    # the posed pictures come after every ordinary one, ranked after their label's ordinary pictures, so the
    # ordinary ranks and the order of the index stay as they were
    placements = [(label, 0, candidates) for label, (_s, _t, candidates) in CURATION.items()]
    placements += [(label, len(CURATION[label][2]), candidates) for label, candidates in POSED.items()]
    for label, first, candidates in placements:
        for rank, cand in enumerate(candidates, start=first):
            kind, key = cand.split(":", 1)
            if cand in seen:  # one picture serving two labels (none now; keep the rule explicit)
                seen[cand]["labels"].append(label)  # type: ignore[union-attr]
                continue
            if kind == "om":
                row = rows[key]
                line = _strip_svg((source / "black" / "svg" / f"{key}.svg").read_text(encoding="utf-8"))
                colour = _strip_svg((source / "color" / "svg" / f"{key}.svg").read_text(encoding="utf-8"))
                if key in BOAT_WATER:
                    line, colour = strip_water(key, line, colour)
                aid = f"openmoji-{key}"
                (out / "assets" / f"{aid}.line.svg").write_text(line, encoding="utf-8")
                (out / "assets" / f"{aid}.colour.svg").write_text(colour, encoding="utf-8")
                entry: dict[str, object] = {
                    "id": aid, "title": row["annotation"], "source": "openmoji", "licence": OPENMOJI_LICENCE,
                    "author": row["openmoji_author"] or "OpenMoji", "attribution": OPENMOJI_ATTRIBUTION,
                    "url": f"https://openmoji.org/library/emoji-{key}/",
                    "tags": sorted({t.strip() for t in (row["tags"] + "," + row["openmoji_tags"]).split(",")
                                    if t.strip()}),
                    "files": {"line": f"assets/{aid}.line.svg", "colour": f"assets/{aid}.colour.svg"},
                    "format": "svg", "box": _content_box([line, colour]),
                }
            elif kind == "sb":
                col, lin = SKETCHBOT_SVGS[key]
                line = _svg("0 0 72 72", f'<g id="line">{lin}</g>')
                colour = _svg("0 0 72 72", f'<g id="color">{col}</g><g id="line">{lin}</g>')
                aid = f"sketchbot-{key.replace(' ', '-')}"
                (out / "assets" / f"{aid}.line.svg").write_text(line, encoding="utf-8")
                (out / "assets" / f"{aid}.colour.svg").write_text(colour, encoding="utf-8")
                entry = {
                    "id": aid, "title": key, "source": "sketchbot", "licence": SKETCHBOT_LICENCE,
                    "author": "sketchbot", "attribution": SKETCHBOT_ATTRIBUTION, "url": None, "tags": [],
                    "files": {"line": f"assets/{aid}.line.svg", "colour": f"assets/{aid}.colour.svg"},
                    "format": "svg", "box": _content_box([line, colour]),
                }
            elif kind == "as":
                rgba = np.asarray(Image.open(as_dir / f"{key}.png").convert("RGBA"))
                ys, xs = np.nonzero(rgba[:, :, 3] > 8)
                rgba = rgba[ys.min(): ys.max() + 1, xs.min(): xs.max() + 1]
                aid = f"abstract-scenes-{key}"
                Image.fromarray(rgba).save(out / "assets" / f"{aid}.colour.png", optimize=True)
                Image.fromarray(abstract_scenes_line_art(rgba)).save(out / "assets" / f"{aid}.line.png",
                                                                     optimize=True)
                entry = {
                    "id": aid, "title": f"{label} ({key}.png)", "source": "abstract-scenes", "licence": AS_LICENCE,
                    "author": "C. L. Zitnick, D. Parikh", "attribution": AS_ATTRIBUTION, "url": None, "tags": [],
                    "files": {"line": f"assets/{aid}.line.png", "colour": f"assets/{aid}.colour.png"},
                    "format": "png", "box": [0, 0, int(rgba.shape[1]), int(rgba.shape[0])],
                }
            else:
                raise ValueError(f"unknown candidate kind {cand!r}")
            entry["labels"] = [label]
            entry["rank"] = rank
            entry["facing"] = FACING.get(cand)
            if cand in DRAWN_SCALE:
                entry["scale"] = DRAWN_SCALE[cand]
            if cand in SEAT:
                entry["seat"] = list(SEAT[cand])
            if cand in WINDOWS:
                entry["windows"] = [list(r) for r in WINDOWS[cand]]
            pose = next((name for name, table in POSES.items() if cand in table), None)
            if pose is not None:
                hip, stature = POSES[pose][cand]
                if entry["facing"] is None:
                    raise ValueError(f"{cand}: a {pose} picture needs a facing (the scene mirrors it to its seat)")
                entry["pose"] = pose
                entry["hip"] = list(hip)
                # a name: drawn at the scale of that standing picture, whose box is the standing figure's height
                entry["stature"] = seen[stature]["box"][3] if isinstance(stature, str) else stature  # type: ignore[index]
            seen[cand] = entry
            assets.append(entry)
    backgrounds = {}
    for context, (col, lin) in _background_svgs().items():
        name = context.replace(" ", "_")
        (out / "backgrounds" / f"{name}.line.svg").write_text(_svg("0 0 297 210", lin), encoding="utf-8")
        (out / "backgrounds" / f"{name}.colour.svg").write_text(_svg("0 0 297 210", col + lin), encoding="utf-8")
        backgrounds[context] = {
            "id": f"sketchbot-bg-{name}", "title": f"{context} background", "source": "sketchbot",
            "licence": SKETCHBOT_LICENCE, "author": "sketchbot", "attribution": SKETCHBOT_ATTRIBUTION,
            "files": {"line": f"backgrounds/{name}.line.svg", "colour": f"backgrounds/{name}.colour.svg"},
        }
    index = {"version": 1, "openmoji_version": OPENMOJI_VERSION, "labels": labels, "assets": assets,
             "backgrounds": backgrounds}
    (out / "library.json").write_text(json.dumps(index, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    _write_docs(out, assets)
    return index


def _write_docs(out: Path, assets: list[dict[str, object]]) -> None:
    om = [a for a in assets if a["source"] == "openmoji"]
    ab = [a for a in assets if a["source"] == "abstract-scenes"]
    lines = [
        "# Attribution", "",
        f"## OpenMoji {OPENMOJI_VERSION}", "",
        "All emojis designed by OpenMoji - the open-source emoji and icon project. License: CC BY-SA 4.0",
        "(https://creativecommons.org/licenses/by-sa/4.0/). Files are unmodified copies of `black/svg/` and",
        "`color/svg/` of the npm package `openmoji@17.0.0`, minus XML comments and indentation, except the boats",
        f"{', '.join(sorted(BOAT_WATER))}: their water patch and waterline are removed and the hull closed.", "",
        "| asset | emoji | author |", "|---|---|---|",
        *[f"| {a['id']} | {a['title']} | {a['author']} |" for a in om],
        "", "## Abstract Scenes clipart", "",
        AS_ATTRIBUTION + ". **Non-commercial use only.** The `.line.png` files are derived by edge extraction",
        "(scripts/import_library.py) and inherit the licence.", "",
        *[f"- {a['id']}: {a['title']}" for a in ab],
        "", "## sketchbot", "",
        "`sketchbot-*` assets and the context backgrounds were drawn for this project (MIT).", "",
    ]
    (out / "ATTRIBUTION.md").write_text("\n".join(lines), encoding="utf-8")
    readme = [
        "# Embedded asset library", "",
        "Generated by `scripts/import_library.py` (do not edit by hand). `library.json` lists per label its synonyms",
        "and tags, and per asset: id, labels, rank (the order change_img walks), title, source, licence, author,",
        "attribution, url, tags, files (`line` = black line art for drawing, `colour` = preview and silhouette),",
        "format (svg or png), `box` (content box in the file's own units: viewBox units for svg, px for png) and",
        "`facing` (left or right: the way the picture's subject looks or travels as drawn; null when it faces the",
        "viewer or has no front), which the scene stage mirrors to the facing its layout asks for; `scale` (only",
        "for pictures of a head alone) the share of the layout box the picture is drawn at.",
        "`seat` (the pictures of seats and mounts: sofa, chair, bench, toilet, horse, bicycle, ...; and of what things",
        "stand on: boats, plates, trays, cutting boards, bridges) is [x0, x1, y] in the same units: the top of the",
        "surface one sits on as drawn (a cushion, the back where a saddle goes, a saddle; a bed's blanket; a deck), or",
        "the face of a dish or a board seen from above the front, below its back rim, where what is on it rests.",
        "`pose` (`seated`, `lying`) marks a picture of a person in a pose, offered only",
        "by `EmbeddedLibrary.posed` and ranked after the label's ordinary pictures; a posed picture also has `hip`",
        "[x, y], the point that rests on the seat (a lying figure's underside at the hip), and `stature`, the height",
        "the same figure has standing (scale = standing box height / stature).",
        "`windows` (the pictures of vehicles one rides inside: car, bus, train, tram, truck, ...) is a list of",
        "[x, y, w, h] in the same units, left to right: the inside of each pane a passenger is seen through (a",
        "vehicle seen from the front: its windscreen).",
        "`backgrounds/` holds sparse line-art backgrounds for the five contexts (297 x 210 viewBox, A4 in mm).",
        "", "Licences: OpenMoji CC BY-SA 4.0; Abstract Scenes clipart CC BY-NC 4.0 (non-commercial only);",
        "sketchbot drawings MIT. See ATTRIBUTION.md.", "",
        "Curation notes (pictures chosen by looking at a contact sheet, `--contact-sheet`):", "",
        *[f"- {k}: {v}" for k, v in NOTES.items()],
        "- looked at and left out: lettuce (1F96C), green salad (1F957) and stadium (1F3DF), whose line art does not",
        "  show the thing; the Abstract Scenes tennis ball (t_5s), whose line art is a plain circle; the words tank,",
        "  trunk, rack and wheel, each of which names several different things (a fish tank or a tank; a steering",
        "  wheel or a tyre), and the ferris wheel (1F3A1), which would make 'wheel' a ferris wheel by word search.",
        "- second round, left out as naming several things: wire (power lines, a wire cage), chip, can (a drink can",
        "  would make 'watering can' one), dish (a plate or a meal), gate (an airport gate), sheet, stick, case,",
        "  trailer, chest, stable, antenna (OpenMoji's is a satellite dish), mask, statue (OpenMoji's are particular",
        "  statues); and sticker, napkin, bun, blanket, closet, marshmallow and apricot, which no source shows;",
        "  the dragon (1F409) stays without a picture: it is the tests' example of an unknown thing.",
        "- a many-word synonym is kept only where its last word is not the label ('lamp post', 'sea lion'): each of",
        "  its words alone finds the label by word search ('toy wagon' made 'toy' a wagon), and 'X label' finds the",
        "  label by its last word anyway.",
        "- windows (issue 12): measured on each picture rendered large, the biggest rectangle inside each pane's fill;",
        "  a bus's glass band is split at its door; the locomotive's (1F682) cab window is filled black; the",
        "  racing car (1F3CE) has an open cockpit and no window.",
        "- lying people: the same figures on their backs in profile, head on the left (the beds' pillow end), feet",
        "  turned up, crown to heel about the standing figure's height; a bed's seat line is its blanket's top.",
        "- not imported (no picture that shows the whole object): kite surfer.",
        "- seated people (issue 12): one side-view pose facing left, thighs forward, lower legs hanging and hands",
        "  forward, that reads right on a chair or a bench and astride a horse or a bicycle; the adults are drawn at",
        "  the scale of OpenMoji's standing person. The Abstract Scenes sitting poses (hb0_25s, hb1_25s ...) sit on",
        "  the ground with the legs stretched out, which does not sit a chair or a horse, so the boy and girl are",
        "  drawn in the clipart's colours. The kick scooter (1F6F4) has no seat: its seat line is its deck.",
        "",
    ]
    (out / "README.md").write_text("\n".join(readme), encoding="utf-8")


def contact_sheet(out: Path, index: dict[str, object], dest: Path, kind: str = "colour") -> None:
    """A labelled grid of every asset (for curating by eye)."""
    from PIL import ImageDraw

    assets = index["assets"]  # type: ignore[index]
    cell, cols = 96, 16
    rows = (len(assets) + cols - 1) // cols
    sheet = Image.new("RGB", (cols * cell, rows * (cell + 12)), "white")
    draw = ImageDraw.Draw(sheet)
    for i, a in enumerate(assets):  # type: ignore[union-attr]
        path = out / a["files"][kind]
        if a["format"] == "svg":
            png = resvg_py.svg_to_bytes(svg_path=str(path), width=cell - 8, height=cell - 8)
            im = Image.open(io.BytesIO(bytes(png))).convert("RGBA")
        else:
            im = Image.open(path).convert("RGBA")
            im.thumbnail((cell - 8, cell - 8))
        x, y = (i % cols) * cell, (i // cols) * (cell + 12)
        sheet.paste(im, (x + 4, y + 2), im)
        draw.text((x + 2, y + cell - 4), f"{a['labels'][0]}:{a['rank']}"[:16], fill="black")
    sheet.save(dest)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--source", type=Path, help="unpacked openmoji npm package (default: npm pack into a temp dir)")
    p.add_argument("--abstract-scenes", type=Path, default=DEFAULT_AS_DIR, help="Abstract Scenes Pngs folder")
    p.add_argument("--out", type=Path, default=ROOT / "data" / "library")
    p.add_argument("--contact-sheet", type=Path, help="also write a contact sheet PNG of all assets")
    args = p.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        source = args.source if args.source else fetch_openmoji(Path(tmp))
        index = build(source, args.out, args.abstract_scenes)
    if args.contact_sheet:
        contact_sheet(args.out, index, args.contact_sheet)
        contact_sheet(args.out, index, args.contact_sheet.with_suffix(".line.png"), kind="line")
    n_assets = len(index["assets"])  # type: ignore[arg-type]
    print(f"{len(index['labels'])} labels, {n_assets} assets, {len(index['backgrounds'])} backgrounds -> {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
