# Everyday situations for the behavioural fidelity measurement (robochar.fidelity.behaviour), written for issue 11:
# ordinary moments in a shared kitchen with a housemate, Sam, none of them from the paper's exam week
# (data/scenarios/exam_week.yaml) or the lab demo. They span pleasant, unpleasant, neutral, social and practical
# moments so that every trait has room to show. Each is one turn: what Sam says and does, the time (day, hour) and
# the objects in the scene (names from data/action_space.yaml).
version: 1
speaker: Sam
situations:
  - {id: E01, time: [1, 7.5], utterance: "Morning. I slept through my alarm again.", cues: "Yawns and shuffles in.",
     scene: [kettle, cup, jasmine_tea, energy_bar, door]}
  - {id: E02, time: [1, 12.5], utterance: "I got the job! They just called me!", cues: "Jumps up and down, grinning.",
     scene: [glass, sparkling_juice, plate, flower, vase]}
  - {id: E03, time: [1, 18.0], utterance: "Can you help me figure out what to cook tonight?", cues: "Opens the fridge and stares into it.",
     scene: [pot, spatula, steak, plate]}
  - {id: E04, time: [1, 21.0], utterance: "My sister cancelled her visit. Again.", cues: "Drops onto a chair and sighs.",
     scene: [cup, jasmine_tea, ice_cream_bowl, cabinet]}
  - {id: E05, time: [2, 8.0], utterance: "Where did I put my keys? I'm going to be late.", cues: "Rushes around, patting her pockets.",
     scene: [door, cabinet, energy_bar, student_id]}
  - {id: E06, time: [2, 13.0], utterance: "I'm trying a new recipe, want to watch?", cues: "Ties on an apron, smiling.",
     scene: [pot, spatula, plate, snack_box]}
  - {id: E07, time: [2, 16.0], utterance: "Ugh, the landlord still hasn't fixed the heater.", cues: "Rubs her cold hands, frowning.",
     scene: [kettle, cup, jasmine_tea, door]}
  - {id: E08, time: [2, 19.5], utterance: "Some friends are coming over in an hour.", cues: "Looks around the messy kitchen.",
     scene: [plate, snack_box, glass, sparkling_juice, cabinet]}
  - {id: E09, time: [3, 9.0], utterance: "Do you think I should take the bus or walk today?", cues: "Looks out of the window.",
     scene: [door, energy_bar, cup]}
  - {id: E10, time: [3, 12.0], utterance: "I burned the toast.", cues: "Holds up a blackened slice and laughs.",
     scene: [plate, energy_bar, snack_box]}
  - {id: E11, time: [3, 17.0], utterance: "My plant finally has a flower!", cues: "Points at the windowsill, delighted.",
     scene: [flower, vase, glass]}
  - {id: E12, time: [3, 22.5], utterance: "I can't sleep. Too much on my mind.", cues: "Wanders in wrapped in a blanket.",
     scene: [kettle, cup, jasmine_tea, ice_cream_bowl]}
  - {id: E13, time: [4, 8.5], utterance: "I forgot to buy milk yesterday.", cues: "Looks into the empty fridge.",
     scene: [cup, energy_bar, door, cabinet]}
  - {id: E14, time: [4, 14.0], utterance: "Guess who ran five kilometres this morning?", cues: "Walks in sweaty and proud.",
     scene: [glass, sparkling_juice, energy_bar, plate]}
  - {id: E15, time: [4, 18.5], utterance: "My friend said something mean about my haircut.", cues: "Touches her hair and looks away.",
     scene: [ice_cream_bowl, cup, jasmine_tea, flower]}
  - {id: E16, time: [4, 20.0], utterance: "Let's do something different tonight.", cues: "Leans on the counter, restless.",
     scene: [snack_box, glass, sparkling_juice, pot]}
  - {id: E17, time: [5, 10.0], utterance: "I have a dentist appointment at eleven.", cues: "Checks the calendar on her phone.",
     scene: [door, cup, energy_bar]}
  - {id: E18, time: [5, 13.5], utterance: "You moved my mug again.", cues: "Crosses her arms.",
     scene: [cup, glass, cabinet]}
  - {id: E19, time: [5, 19.0], utterance: "Thanks for dinner yesterday, it was lovely.", cues: "Smiles warmly.",
     scene: [plate, steak, pot, flower]}
  - {id: E20, time: [5, 23.0], utterance: "Long day. I'm just going to sit here for a bit.", cues: "Slumps on the stool, quiet.",
     scene: [cup, jasmine_tea, ice_cream_bowl, snack_box]}
  - {id: E21, time: [6, 11.0], utterance: "The neighbours' dog got into the garden again.", cues: "Shakes her head, half smiling.",
     scene: [door, snack_box, plate]}
  - {id: E22, time: [6, 15.0], utterance: "I'm thinking about learning to paint.", cues: "Flips through a magazine.",
     scene: [flower, vase, cup, jasmine_tea]}
