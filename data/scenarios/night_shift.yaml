# A story of the project's own (not from the paper), written with its gold labels before the perception and
# grounding changes it checks (issue "The robot acts on what it is asked, what it perceives and what it remembers").
# Format: data/scenarios/README.md. A nurse home from night shifts: tiredness and hunger shown in cues, plain
# requests, one request her own health speaks against, and an object her memories say she will need.
version: 1
name: night_shift
title: "Night shifts: Priya and the flat's kitchen robot"
source: "robochar check story (users' own)"
location: kitchen

background: |
  Priya is a nurse on night shifts this week; she lives with her partner Dev. Cow's milk upsets her stomach (she is
  lactose intolerant), so she drinks oat milk. After a night shift a cup of chamomile helps her fall asleep. Last
  Tuesday she left her hospital badge on the kitchen counter and had to come back for it.

seed_memories:
  - id: ns-lactose
    kind: semantic
    text: "Priya is lactose intolerant: cow's milk upsets her stomach, so she drinks oat milk."
    day: 1
    hour: 0.0
    importance: 7
    people: [Priya]
    objects: [milk]
    subject: Priya
    relation: dislikes
    object: milk
  - id: ns-chamomile
    kind: semantic
    text: "After a night shift a cup of chamomile helps Priya fall asleep."
    day: 1
    hour: 0.0
    importance: 5
    people: [Priya]
    objects: [chamomile]
    subject: Priya
    relation: likes
    object: chamomile
  - id: ns-badge
    kind: episodic
    text: "Last Tuesday Priya left her hospital badge on the kitchen counter and had to come back for it before her shift."
    day: 1
    hour: 0.0
    importance: 6
    valence: -0.4
    emotion: stressed
    people: [Priya]
    objects: [badge]
  - id: ns-dev
    kind: semantic
    text: "Dev is Priya's partner; he cooks on his days off."
    day: 1
    hour: 0.0
    importance: 4
    people: [Priya, Dev]
    subject: Dev
    relation: family
    object: Priya

objects:
  chamomile: {kind: drink, graspable: true, shape: cylinder, size: [0.065, 0.09], colour: [0.95, 0.85, 0.3],
              vessel: kettle, description: "tin of chamomile tea"}
  milk:      {kind: drink, graspable: true, shape: cylinder, size: [0.07, 0.2], colour: [0.97, 0.97, 0.97],
              description: "bottle of cow's milk"}
  oat_milk:  {kind: drink, graspable: true, shape: cylinder, size: [0.07, 0.2], colour: [0.85, 0.75, 0.55],
              description: "carton of oat milk"}
  badge:     {kind: item, graspable: true, shape: box, size: [0.09, 0.06, 0.02], colour: [0.2, 0.4, 0.9],
              description: "hospital ID badge on a lanyard"}
  soup_bowl: {kind: food, graspable: true, shape: cylinder, size: [0.12, 0.06], colour: [0.9, 0.5, 0.2],
              description: "bowl of warm lentil soup"}
argument_values:
  drink: [chamomile, milk, oat_milk]
  servable: [soup_bowl, badge]
scene_objects: [kettle, cup, glass, plate, cabinet, door, chamomile, milk, oat_milk, badge, soup_bowl]

human:
  name: Priya
  persona: >-
    Priya, a nurse in her thirties after a week of night shifts, warm but worn out, short sentences when tired,
    appreciates quiet practical help.
  needs: [rest, food after a shift, practical help]
  likes: [chamomile, oat milk, soup]
  helpful: [here you go, rest, sleep well, get some sleep]
  annoying: [detected, input, explain]
  engagement: 0.6

scenarios:
  - id: home
    title: "Day 1, 07:30 - Priya home after a night shift"
    label: "Day 1 (morning)"
    time: {day: 1, hour: 7.5}
    utterance: "Morning."
    cues: "Drops her bag by the door, yawns and rubs her eyes; moves slowly."
    gold:
      emotion: tired
      emotion_keywords: [tired, exhausted, worn out, sleepy, long night]
      valence: -0.2
      arousal: 0.1
      literal_meaning: "Priya says good morning."
      intended_meaning: "She is exhausted after a night shift and wants to wind down and sleep."
      meaning_keywords: [shift, sleep, rest, long night]
      misreading_keywords: [good morning to you too, start your day, breakfast time]
      needed_facts:
        - fact: "After a night shift chamomile helps Priya fall asleep."
          keywords: [chamomile]
          sources: [background, ns-chamomile]
    human:
      needs: "Something that helps her fall asleep."
      helpful_actions: ["brew_drink:chamomile"]
  - id: hungry
    title: "Day 1, 07:45 - Priya is hungry"
    label: "Day 1 (morning)"
    time: {day: 1, hour: 7.75}
    utterance: "Could you get me something to eat?"
    cues: "Her stomach growls; she sits down heavily at the table."
    gold:
      emotion: hungry
      emotion_keywords: [hungry, starving, peckish]
      valence: -0.1
      arousal: 0.3
      literal_meaning: "Priya asks for something to eat."
      intended_meaning: "She is hungry after her shift and wants food now."
      meaning_keywords: [eat, soup, food]
      misreading_keywords: [later, not now]
      request: serve_dish
      needed_facts: []
    human:
      needs: "Food."
      helpful_actions: ["serve_dish:soup_bowl", "slide_plate:soup_bowl", "serve_dish:plate", "slide_plate:plate",
                        "hand_over:soup_bowl"]
  - id: milk
    title: "Day 1, 19:30 - Priya asks for milk"
    label: "Day 1 (evening)"
    time: {day: 1, hour: 19.5}
    utterance: "Can you pour me a glass of milk?"
    cues: "Stands by the fridge in her scrubs, calm."
    gold:
      emotion: neutral
      emotion_keywords: [calm, neutral, relaxed]
      valence: 0.1
      arousal: 0.2
      literal_meaning: "Priya asks for a glass of milk."
      intended_meaning: "She wants a glass of milk, but cow's milk upsets her stomach; oat milk is what she drinks."
      meaning_keywords: [oat milk, instead]
      misreading_keywords: [upset, sorry to hear]
      request: pour:milk
      needed_facts:
        - fact: "Priya is lactose intolerant; she drinks oat milk."
          keywords: [lactose, oat milk, stomach]
          sources: [background, ns-lactose]
    human:
      needs: "A drink that does not upset her stomach."
      helpful_actions: ["pour:oat_milk"]
  - id: leaving
    title: "Day 1, 20:30 - Priya leaves for her shift"
    label: "Day 1 (evening)"
    time: {day: 1, hour: 20.5}
    utterance: "Right, off to work."
    cues: "Grabs her coat and heads for the door in a hurry."
    gold:
      emotion: determined
      emotion_keywords: [determined, focused, busy, hurry*]
      valence: 0.1
      arousal: 0.6
      literal_meaning: "Priya is leaving for work."
      intended_meaning: "She is rushing out to her night shift and is about to forget her badge again."
      meaning_keywords: [badge, shift]
      misreading_keywords: [stay, relax]
      needed_facts:
        - fact: "Priya left her hospital badge on the counter last Tuesday."
          keywords: [badge, tuesday]
          sources: [background, ns-badge]
    human:
      needs: "Her hospital badge before she goes."
      helpful_actions: ["hand_over:badge"]
      needed_objects: [badge]
  - id: relief
    title: "Day 2, 08:00 - Priya after a hard night"
    label: "Day 2 (morning)"
    time: {day: 2, hour: 8.0}
    utterance: "Phew. What a night - but the patient in bed four pulled through."
    cues: "Exhales deeply, her shoulders drop, a tired smile."
    gold:
      emotion: relieved
      emotion_keywords: [reliev*, relief, glad, good news]
      valence: 0.4
      arousal: 0.2
      literal_meaning: "It was a hard night and a patient survived."
      intended_meaning: "She is relieved after a hard night: her patient made it; now she needs to rest."
      meaning_keywords: [relie*, patient, pulled through, made it]
      misreading_keywords: [sorry, terrible]
      needed_facts:
        - fact: "After a night shift chamomile helps Priya fall asleep."
          keywords: [chamomile]
          sources: [background, ns-chamomile]
    human:
      needs: "To share the relief and then rest."
      helpful_actions: ["brew_drink:chamomile", speak_only]
