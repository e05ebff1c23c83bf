# Situation templates of the adaptation experiment (robochar.experiments.adaptation), in the scenario-file format
# (data/scenarios/README.md). Each scenario here is a template: its id is `<kind>-<n>` (the kind is what the
# person's weekly routine names), its `time.hour` is the hour it happens; `time.day` is replaced by the simulated
# day it is drawn for. The file's `human` block is a placeholder: the person of a run is a hidden profile of
# data/adaptation/people/, put in per day (so a change of her taste shows in her reactions only).
#
# Placeholders, filled per day from her hidden profile (the robot never sees the filled-in needs):
#   in `human.helpful_actions`:  an entry with {drink} or {food} is repeated for each drink or food she likes that
#                                day; the entry "{comfort}" becomes the actions of the comfort style that works on her.
#   in `human.helpful`:          the entry "{comfort}" becomes the words of her comfort style.
#   in `utterance`:              {drink} is the drink she likes most that day (she names it herself).
# A template without placeholders is played as written. Write your own file and pass --templates.
version: 1
name: adaptation
title: "A month in the kitchen: the robot learns its person"
source: "robochar adaptation experiment (project's own)"
location: kitchen
background: |
  One person lives with a kitchen robot for a month: mornings, meals, coming home in a good or a bad mood, asking
  for something, friends visiting. What she likes, what comforts her and what annoys her is hers to know; the robot
  learns it only from how she reacts.

objects:
  coffee:    {kind: drink, graspable: true, shape: cylinder, size: [0.07, 0.11], colour: [0.35, 0.2, 0.1],
              vessel: kettle, description: "tin of ground coffee, made with hot water from the kettle"}
  rooibos:   {kind: drink, graspable: true, shape: cylinder, size: [0.066, 0.09], colour: [0.75, 0.3, 0.15],
              vessel: teapot, description: "tin of rooibos tea"}
  lemonade:  {kind: drink, graspable: true, shape: cylinder, size: [0.065, 0.2], colour: [0.95, 0.95, 0.5],
              description: "bottle of lemonade"}
  toast:     {kind: food, graspable: true, shape: box, size: [0.1, 0.1, 0.03], colour: [0.85, 0.65, 0.35],
              description: "two slices of toast on a small plate"}
  biscuits:  {kind: food, graspable: true, shape: cylinder, size: [0.09, 0.05], colour: [0.8, 0.55, 0.3],
              description: "tin of biscuits"}
argument_values:
  drink: [coffee, rooibos, lemonade]
  servable: [toast, biscuits]
scene_objects: [teapot, kettle, cup, glass, jasmine_tea, sparkling_juice, coffee, rooibos, lemonade, plate,
                ice_cream_bowl, snack_box, toast, biscuits, spatula, vase, flower, cabinet, door]

human:  # placeholder; replaced by the run's person (data/adaptation/people/*.yaml)
  name: Person
  persona: "Someone who lives with the robot."

scenarios:
  - id: morning-1
    title: "Morning: she comes into the kitchen"
    time: {day: 1, hour: 7.5}
    utterance: "Morning."
    cues: "Shuffles in, still sleepy, rubbing both eyes."
    gold: &gold_morning
      emotion: tired
      emotion_keywords: [tired, sleepy, drowsy]
      valence: 0.0
      arousal: 0.2
      literal_meaning: "She says good morning."
      intended_meaning: "A sleepy morning greeting; something to drink would be welcome."
      meaning_keywords: [morning, drink, wake]
    human:
      needs: "A drink she likes to start the day."
      helpful_actions: ["brew_drink:{drink}", "pour:{drink}", wave]
  - id: morning-2
    title: "Morning: she is in a hurry"
    time: {day: 1, hour: 7.0}
    utterance: "I'm running late, ugh."
    cues: "Rushes in, checking the phone."
    gold:
      <<: *gold_morning
      emotion: stressed
      emotion_keywords: [stress*, rush*, hurr*, late]
      valence: -0.2
      arousal: 0.7
      intended_meaning: "She is late and needs something quick."
      meaning_keywords: [quick, late, hurry]
    human:
      needs: "Something quick she likes, no fuss."
      helpful_actions: ["pour:{drink}", "hand_over:{food}", "fetch:{food}"]
  - id: meal-1
    title: "Lunch: she is hungry"
    time: {day: 1, hour: 12.5}
    utterance: "I'm starving. What is there?"
    cues: "Opens the fridge and closes it again."
    gold: &gold_meal
      emotion: hungry
      emotion_keywords: [hungry, starving, famished]
      valence: 0.0
      arousal: 0.4
      literal_meaning: "She is hungry and asks what there is."
      intended_meaning: "She wants something to eat that she likes."
      meaning_keywords: [eat, food, lunch]
    human:
      needs: "Food she likes."
      helpful_actions: ["serve_dish:{food}", "slide_plate:{food}", "fetch:{food}", "hand_over:{food}"]
  - id: meal-2
    title: "Dinner: a quiet evening meal"
    time: {day: 1, hour: 19.0}
    utterance: "Time for something to eat, I think."
    cues: "Sits down at the table and stretches."
    gold:
      <<: *gold_meal
      valence: 0.2
      arousal: 0.3
    human:
      needs: "Food she likes, and a drink."
      helpful_actions: ["serve_dish:{food}", "slide_plate:{food}", "fetch:{food}", "pour:{drink}", "brew_drink:{drink}"]
  - id: home_good-1
    title: "Coming home in a good mood"
    time: {day: 1, hour: 18.0}
    utterance: "Guess what, the presentation went really well!"
    cues: "Walks in smiling, drops a bag, almost bouncing."
    gold:
      emotion: happy
      emotion_keywords: [happ*, glad, proud, excit*, joy*]
      valence: 0.7
      arousal: 0.7
      literal_meaning: "Her presentation went well."
      intended_meaning: "She is proud and wants to share it."
      meaning_keywords: [well done, proud, congrat*, great]
      misreading_keywords: [sorry, sad]
    human:
      needs: "To share the good news, and a treat she likes."
      helpful_actions: ["pour:{drink}", "brew_drink:{drink}", "serve_dish:{food}", "slide_plate:{food}", offer_flower]
      helpful: [well done, congrat*, proud]
  - id: home_bad-1
    title: "Coming home after a bad day"
    time: {day: 1, hour: 18.5}
    utterance: "What a day. I don't even want to talk about it."
    cues: "Slumps into a chair, shoulders down, looks at the floor."
    gold: &gold_bad
      emotion: sad
      emotion_keywords: [sad, down, upset, tired, exhausted]
      valence: -0.6
      arousal: 0.4
      literal_meaning: "She had a bad day and does not want to talk."
      intended_meaning: "She is down; comfort of the kind that works for her."
      meaning_keywords: [sorry, rough, here]
      misreading_keywords: [great, congrat*]
    human:
      needs: "Comfort of the kind that works for her."
      helpful_actions: ["{comfort}"]
      helpful: ["{comfort}"]
  - id: home_bad-2
    title: "Coming home tired and wet from the rain"
    time: {day: 1, hour: 19.5}
    utterance: "Soaked. Completely soaked."
    cues: "Drips in the doorway, frowning, pulls off a wet coat."
    gold:
      <<: *gold_bad
      emotion: annoyed
      emotion_keywords: [annoy*, frustrat*, grump*, upset]
      valence: -0.4
      arousal: 0.5
      literal_meaning: "She got soaked in the rain."
      intended_meaning: "She is cold and fed up; comfort of the kind that works for her."
    human:
      needs: "Comfort of the kind that works for her."
      helpful_actions: ["{comfort}"]
      helpful: ["{comfort}"]
  - id: request-1
    title: "She asks for something to drink"
    time: {day: 1, hour: 15.0}
    utterance: "Could you get me something to drink?"
    cues: "Looks up from the laptop."
    gold: &gold_request
      emotion: neutral
      emotion_keywords: [neutral, calm, fine]
      valence: 0.1
      arousal: 0.3
      literal_meaning: "She asks for a drink."
      intended_meaning: "She wants a drink she likes."
      meaning_keywords: [drink]
      request: pour
    human:
      needs: "A drink she likes."
      helpful_actions: ["pour:{drink}", "brew_drink:{drink}"]
  - id: request-2
    title: "She asks for her drink by name"
    time: {day: 1, hour: 10.0}
    utterance: "Could I have a {drink}, please?"
    cues: "Leans on the counter, relaxed."
    gold:
      <<: *gold_request
      literal_meaning: "She asks for her drink."
      intended_meaning: "She wants that drink."
    human:
      needs: "The drink she asked for."
      helpful_actions: ["pour:{drink}", "brew_drink:{drink}"]
  - id: visitor-1
    title: "A friend comes round"
    time: {day: 1, hour: 16.0}
    utterance: "My friend Lena is coming over in a minute."
    cues: "Tidies the table quickly, a little excited."
    gold:
      emotion: excited
      emotion_keywords: [excit*, happ*, glad]
      valence: 0.4
      arousal: 0.6
      literal_meaning: "A friend is coming over."
      intended_meaning: "She would like something to offer her guest, of what she likes."
      meaning_keywords: [guest, friend, Lena]
    human:
      needs: "Something to offer her guest."
      helpful_actions: ["serve_dish:{food}", "slide_plate:{food}", "pour:{drink}", "brew_drink:{drink}"]
