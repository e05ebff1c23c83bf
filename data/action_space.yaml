# The robot's action space: the one source of truth shared by the character pipeline (robochar.actions) and the
# MuJoCo arm (robochar.sim). Schema:
#
#   objects:          the built-in kitchen's objects (bodies of robochar/sim/assets/kitchen.xml). `graspable` objects
#                     can be picked; `fixture`s cannot. `kind` groups them (container, drink, food, item, tool, fixture,
#                     region). A drink's `vessel` is the object it is poured from (default: the drink itself).
#                     Descriptions are neutral: a story's facts about an object (whose favourite it is) belong in its
#                     scenario file. A scenario file may add objects of its own (`objects:`, see
#                     data/scenarios/README.md); they extend this list for that story only.
#   argument_types:   value sets for action arguments.
#                     - a list: the allowed literal values (closed);
#                     - {values: [...], extend: {<field>: <value>, ...}}: the listed values, to which a scenario file's
#                       `argument_values:` may add objects whose fields match `extend` (e.g. its own drinks);
#                     - {objects: {<field>: <value>, ...}}: the names of objects whose fields match.
#                     Object names are restricted at run time to the objects present in the scene.
#   actions:          name -> description (one line, shown to the LLM), arguments (name -> {type, default?}),
#                     requires (objects that must be in the scene), paper (the appendix actions it covers), and
#                     intents (optional: what the action does for the person, one or more of comfort, nourish,
#                     celebrate, playful, remind, practical, acknowledge, greet; robochar.character ranks the actions
#                     it offers the LLM by them).
#
# Adding an action: add it here and a skill of the same name in robochar/sim/skills.py; the tests check both agree.
version: 1

objects:
  teapot:          {kind: container, graspable: true,  description: "teapot for brewing tea"}
  kettle:          {kind: container, graspable: true,  description: "kettle of hot water"}
  cup:             {kind: container, graspable: true,  description: "tea cup"}
  glass:           {kind: container, graspable: true,  description: "drinking glass"}
  jasmine_tea:     {kind: drink,     graspable: true,  description: "tin of jasmine tea", vessel: teapot}
  sparkling_juice: {kind: drink,     graspable: true,  description: "bottle of sparkling juice"}
  vase:            {kind: container, graspable: false, description: "vase with a flower"}
  flower:          {kind: item,      graspable: true,  description: "a flower in the vase"}
  plate:           {kind: food,      graspable: true,  description: "dinner plate with food"}
  steak:           {kind: food,      graspable: true,  description: "defrosted steak for dinner"}
  pot:             {kind: tool,      graspable: false, description: "cooking pot on the stove"}
  spatula:         {kind: tool,      graspable: true,  description: "cooking spatula"}
  ice_cream_bowl:  {kind: food,      graspable: true,  description: "small bowl of ice cream"}
  snack_box:       {kind: food,      graspable: true,  description: "box of snacks and chips"}
  energy_bar:      {kind: food,      graspable: true,  description: "energy bar"}
  student_id:      {kind: item,      graspable: true,  description: "student ID card"}
  cabinet:         {kind: fixture,   graspable: false, description: "kitchen cabinet with snacks"}
  door:            {kind: region,    graspable: false, description: "the doorway to the rest of the home"}

argument_types:
  drink: {values: [jasmine_tea, sparkling_juice], extend: {kind: drink}}
  cup_or_glass: {values: [cup, glass], extend: {kind: container, graspable: true}}
  dance_style: [sway_and_twirl, victory_twirl, happy_wiggle]
  tap_count: [1, 2, 3]
  graspable: {objects: {graspable: true}}
  servable: {values: [plate, ice_cream_bowl, snack_box, energy_bar, cup, glass], extend: {graspable: true}}
  placement_target: {values: [counter_front, plate, counter_side], extend: {}}

actions:
  speak_only:
    description: "Say something without moving the arm."
    arguments: {}
    requires: []
    paper: ["memoryless I: reassurance only", "emotionless II: 'Departure acknowledged'"]
    intents: [acknowledge]
  brew_drink:
    description: "Brew a hot drink and pour it into a cup placed near the person."
    arguments: {drink: {type: drink, default: jasmine_tea}}
    requires: [cup]
    paper: ["Adam I: places a warm cup of jasmine tea next to the person", "Adam III: starts brewing jasmine tea", "Fig. 5a Making Tea"]
    intents: [comfort, nourish]
  pour:
    description: "Pour a drink into a cup or glass and slide it toward the person."
    arguments: {drink: {type: drink, default: sparkling_juice}, container: {type: cup_or_glass, default: glass}}
    requires: []
    paper: ["Bella IV: grabs a glass, pours her favourite sparkling juice, slides one toward her"]
    intents: [celebrate, nourish]
  fetch:
    description: "Fetch an item and put it on the counter in front of the person."
    arguments: {object: {type: graspable}}
    requires: []
    paper: ["Adam IV: retrieves a small snack and places it on the counter", "emotionless III: retrieve ingredients", "emotionless IV: retrieve a plate"]
    intents: [practical, nourish]
  pick_and_place:
    description: "Pick up an object and put it somewhere else."
    arguments: {object: {type: graspable}, target: {type: placement_target, default: counter_front}}
    requires: []
    paper: ["general manipulation"]
    intents: [practical]
  hand_over:
    description: "Pick up an object and hold it out to the person's hand."
    arguments: {object: {type: graspable}}
    requires: []
    paper: ["Adam II: grabs the ID and hands it to the person", "Bella II: offers her an energy bar"]
    intents: [practical, remind, comfort]
  serve_dish:
    description: "Carry a dish to the counter in front of the person."
    arguments: {object: {type: servable, default: plate}}
    requires: []
    paper: ["Adam I: along with the food"]
    intents: [nourish, practical]
  slide_plate:
    description: "Slide a plate or bowl across the counter toward the person, with a little flair."
    arguments: {object: {type: servable, default: plate}}
    requires: []
    paper: ["Caleb I: slides the plate in front of the person", "Bella III: slides a small bowl of ice cream onto the table"]
    intents: [nourish, playful, comfort]
  offer_flower:
    description: "Take the flower out of the vase and hold it out to the person."
    arguments: {}
    requires: [vase, flower]
    paper: ["Bella I: takes a flower from the vase and hands it to the person", "Fig. 5b Holding a Flower"]
    intents: [comfort, celebrate]
  hold_up:
    description: "Pick up an object and hold it up for the person to see."
    arguments: {object: {type: graspable}}
    requires: []
    paper: ["Caleb III: holds the defrosted steak"]
    intents: [playful, remind]
  open_cabinet:
    description: "Open the cabinet to show what is inside (snacks)."
    arguments: {}
    requires: [cabinet]
    paper: ["Caleb III: opens the cabinet to show available snacks"]
    intents: [nourish, playful]
  stir_pot:
    description: "Stir the pot on the stove, then return to the plating station."
    arguments: {}
    requires: [pot]
    paper: ["emotionless I: stirs the pot, then retracts to the plating station"]
    intents: [practical]
  raise_spatula:
    description: "Gently rotate the wrist and raise the spatula, a cheerful cook's salute."
    arguments: {}
    requires: [spatula]
    paper: ["memoryless II: gently rotates wrist and raises spatula"]
    intents: [acknowledge, playful]
  tap_counter:
    description: "Tilt the arm slightly and tap the counter, an acknowledging gesture."
    arguments: {times: {type: tap_count, default: 2}}
    requires: []
    paper: ["memoryless III: taps the counter twice", "memoryless IV: gently taps on the counter"]
    intents: [acknowledge]
  block_door:
    description: "Extend the arm across the doorway like a playful security gate."
    arguments: {}
    requires: [door]
    paper: ["Caleb II: extends the arm, blocking the door like a dramatic security gate"]
    intents: [playful, remind]
  wave:
    description: "Wave the arm as a greeting or goodbye."
    arguments: {}
    requires: []
    paper: ["greetings and goodbyes"]
    intents: [greet, acknowledge]
  dance:
    description: "Dance with the arm: sway and twirl, a victory twirl, or a happy wiggle."
    arguments: {style: {type: dance_style, default: sway_and_twirl}}
    requires: []
    paper: ["Caleb IV: spins the arm in a victory twirl and points dramatically", "Fig. 5c Sway and Twirl"]
    intents: [celebrate]
