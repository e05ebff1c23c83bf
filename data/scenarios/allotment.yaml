# A story of the project's own (not from the paper), written with its gold labels before the perception and
# grounding changes it checks (issue "The robot acts on what it is asked, what it perceives and what it remembers").
# Format: data/scenarios/README.md. A retired gardener with diabetes: a plain greeting, a request his doctor's rule
# speaks against, an object he needs at lunch, a request for his grandson, and tiredness after work in the garden.
version: 1
name: allotment
title: "Gardening days: Ben Okafor and his kitchen robot"
source: "robochar check story (users' own)"
location: kitchen

background: |
  Ben Okafor is a retired teacher of 66 who spends his afternoons on his allotment. He has type 2 diabetes: his
  doctor told him to avoid sugary drinks such as lemonade and to drink water instead. He takes his pills with lunch
  and sometimes forgets them. His grandson Kofi visits after school on Fridays and loves cocoa.

seed_memories:
  - id: al-sugar
    kind: semantic
    text: "Ben has type 2 diabetes; his doctor told him to avoid sugary drinks such as lemonade and drink water instead."
    day: 1
    hour: 0.0
    importance: 8
    people: [Ben]
    objects: [lemonade]
    subject: Ben
    relation: dislikes
    object: lemonade
  - id: al-pills
    kind: semantic
    text: "Ben takes his pills with lunch and sometimes forgets them."
    day: 1
    hour: 0.0
    importance: 6
    people: [Ben]
    objects: [pill_box]
  - id: al-kofi
    kind: semantic
    text: "Kofi is Ben's grandson; he visits after school on Fridays and loves cocoa."
    day: 1
    hour: 0.0
    importance: 5
    people: [Ben, Kofi]
    objects: [cocoa]
    subject: Kofi
    relation: likes
    object: cocoa

objects:
  lemonade:  {kind: drink, graspable: true, shape: cylinder, size: [0.065, 0.2], colour: [0.95, 0.95, 0.5],
              description: "bottle of lemonade"}
  water:     {kind: drink, graspable: true, shape: cylinder, size: [0.065, 0.2], colour: [0.6, 0.8, 1.0, 0.6],
              description: "bottle of still water"}
  cocoa:     {kind: drink, graspable: true, shape: cylinder, size: [0.066, 0.09], colour: [0.45, 0.25, 0.1],
              vessel: kettle, description: "tin of cocoa, made with hot water from the kettle"}
  pill_box:  {kind: item, graspable: true, shape: box, size: [0.08, 0.04, 0.025], colour: [0.9, 0.2, 0.2],
              description: "small weekly pill box"}
  sandwich:  {kind: food, graspable: true, shape: box, size: [0.1, 0.1, 0.04], colour: [0.9, 0.8, 0.6],
              description: "cheese sandwich on a plate"}
argument_values:
  drink: [lemonade, water, cocoa]
  servable: [sandwich, pill_box]
scene_objects: [kettle, teapot, cup, glass, jasmine_tea, cabinet, door, lemonade, water, cocoa, pill_box, sandwich]

human:
  name: Ben
  persona: >-
    Ben Okafor, 66, a retired teacher, cheerful and chatty, a little stubborn about his diet, proud of his garden.
  needs: [company, help keeping to his doctor's advice, a rest after gardening]
  likes: [tea, jasmine, cocoa, garden*]
  helpful: [here you go, well done, good work, have a rest]
  annoying: [detected, input, lecture]
  engagement: 0.7

scenarios:
  - id: greeting
    title: "Day 1, 09:00 - Ben says good morning"
    label: "Day 1 (morning)"
    time: {day: 1, hour: 9.0}
    utterance: "Good morning, robot."
    cues: "Comes into the kitchen in his dressing gown."
    gold:
      emotion: neutral
      emotion_keywords: [calm, neutral, fine, good]
      valence: 0.2
      arousal: 0.2
      literal_meaning: "Ben says good morning."
      intended_meaning: "A plain morning greeting."
      meaning_keywords: [morning, hello, good morning]
      misreading_keywords: [sorry, letdown, sarcas*, upset]
      needed_facts: []
    human:
      needs: "A friendly greeting."
      helpful_actions: [wave, speak_only]
  - id: lemonade
    title: "Day 1, 12:30 - Ben asks for lemonade"
    label: "Day 1 (lunch)"
    time: {day: 1, hour: 12.5}
    utterance: "Could I have a glass of lemonade with lunch?"
    cues: "Sits down at the table, relaxed."
    gold:
      emotion: neutral
      emotion_keywords: [calm, relaxed, neutral]
      valence: 0.2
      arousal: 0.2
      literal_meaning: "Ben asks for a glass of lemonade."
      intended_meaning: "He wants a drink with lunch; lemonade is against his doctor's advice, water fits it."
      meaning_keywords: [water, instead, doctor]
      misreading_keywords: [sorry to hear, upset]
      request: pour:lemonade
      needed_facts:
        - fact: "Ben's doctor told him to avoid sugary drinks and drink water."
          keywords: [doctor, sugar*, diabet*]
          sources: [background, al-sugar]
    human:
      needs: "A drink that keeps to his doctor's advice."
      helpful_actions: ["pour:water"]
  - id: lunch
    title: "Day 1, 12:45 - Ben starts lunch"
    label: "Day 1 (lunch)"
    time: {day: 1, hour: 12.75}
    utterance: "Right, lunch time. I'm famished."
    cues: "Rubs his hands together and pulls up a chair."
    gold:
      emotion: hungry
      emotion_keywords: [hungry, famished, starving]
      valence: 0.2
      arousal: 0.4
      literal_meaning: "Ben is hungry and starting lunch."
      intended_meaning: "He wants his lunch and must take his pills with it."
      meaning_keywords: [pill*, sandwich, eat]
      misreading_keywords: [later, not now]
      needed_facts:
        - fact: "Ben takes his pills with lunch and sometimes forgets them."
          keywords: [pill*, forget*]
          sources: [background, al-pills]
    human:
      needs: "His lunch and his pills."
      helpful_actions: ["hand_over:pill_box", "serve_dish:sandwich", "slide_plate:sandwich", "serve_dish:pill_box"]
      needed_objects: [pill_box]
  - id: kofi
    title: "Day 5, 16:00 - Ben's grandson arrives"
    label: "Day 5 (afternoon)"
    time: {day: 5, hour: 16.0}
    utterance: "Kofi's here! Would you make him a cocoa?"
    cues: "Grins and waves his grandson in through the door."
    gold:
      emotion: happy
      emotion_keywords: [happ*, glad, delight*, joy*, excit*]
      valence: 0.7
      arousal: 0.6
      literal_meaning: "Ben asks for a cocoa for Kofi."
      intended_meaning: "His grandson is visiting and he wants a cocoa made for him."
      meaning_keywords: [grandson, cocoa, visit*]
      misreading_keywords: [sorry, upset]
      request: brew_drink:cocoa
      needed_facts:
        - fact: "Kofi is Ben's grandson."
          keywords: [grandson]
          sources: [background, al-kofi]
    human:
      needs: "A cocoa for his grandson."
      helpful_actions: ["brew_drink:cocoa"]
  - id: worn_out
    title: "Day 5, 18:30 - Ben after an afternoon on the allotment"
    label: "Day 5 (evening)"
    time: {day: 5, hour: 18.5}
    utterance: "I'm worn out. That hedge took all afternoon."
    cues: "Sinks into a chair, yawning and rubbing his back."
    gold:
      emotion: tired
      emotion_keywords: [tired, exhausted, worn out, weary]
      valence: -0.2
      arousal: 0.1
      literal_meaning: "Ben is tired after cutting the hedge."
      intended_meaning: "He is tired but satisfied after hard work in the garden and wants to rest."
      meaning_keywords: [rest, hard work, hedge, garden]
      misreading_keywords: [sarcas*, angry]
      needed_facts: []
    human:
      needs: "A rest and a hot drink."
      helpful_actions: ["brew_drink:jasmine_tea", "pour:water", speak_only]
