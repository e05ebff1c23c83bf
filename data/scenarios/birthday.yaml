# A story of a user's own with its own objects (not from the paper): Noah's birthday. The cake, the gift box, the
# cocoa, the lemonade, the blue mug, the orange, the party tray and the hamper are not in the built-in kitchen; this
# file declares them (`objects:`) and adds them to the action arguments (`argument_values:`), for this story only.
# The tests run it end to end with the arm on (tests/test_sim_story.py). Format: data/scenarios/README.md.
version: 1
name: birthday
title: "Noah's birthday: the kitchen robot helps with the party"
source: "robochar example (users' own)"
location: kitchen

background: |
  Noah turns thirty today and is not thrilled about it. His sister Lena is coming over in the evening with friends.
  Noah drinks cocoa every morning; a lemonade is his idea of a party drink. The gift box on the counter is from Lena.

seed_memories:
  - id: birthday-noah-cocoa
    kind: semantic
    text: "Noah drinks a mug of cocoa every morning."
    day: 1
    hour: 0.0
    importance: 5
    people: [Noah]
    objects: [cocoa, mug]
    subject: Noah
    relation: likes
    object: cocoa
  - id: birthday-lena-gift
    kind: episodic
    text: "Lena left a gift box for Noah's birthday on the kitchen counter yesterday."
    day: 1
    hour: 0.0
    importance: 6
    valence: 0.5
    people: [Noah, Lena]
    objects: [gift_box]
  - id: birthday-lena-sister
    kind: semantic
    text: "Lena is Noah's sister."
    day: 1
    hour: 0.0
    importance: 5
    people: [Noah, Lena]
    subject: Lena
    relation: family
    object: Noah

# The story's own objects. Sizes are full extents in metres; colours RGB in [0, 1].
objects:
  birthday_cake: {kind: food, graspable: true, shape: cylinder, size: [0.09, 0.06], colour: [0.95, 0.35, 0.75],
                  description: "small round cake on a card base"}
  gift_box:      {kind: item, graspable: true, shape: box, size: [0.1, 0.07, 0.07], colour: [0.1, 0.75, 0.85],
                  mass: 0.25, description: "wrapped gift box"}
  cocoa:         {kind: drink, graspable: true, shape: cylinder, size: [0.066, 0.09], colour: [0.45, 0.25, 0.1],
                  vessel: kettle, description: "tin of cocoa, made with hot water from the kettle"}
  lemonade:      {kind: drink, graspable: true, shape: cylinder, size: [0.062, 0.19], colour: [0.95, 0.9, 0.15],
                  description: "bottle of lemonade"}
  mug:           {kind: container, graspable: true, shape: cup, colour: [0.15, 0.35, 0.95],
                  description: "large blue mug"}
  orange:        {kind: food, graspable: true, shape: sphere, size: [0.07], colour: [1.0, 0.5, 0.0],
                  description: "an orange"}
  party_tray:    {kind: fixture, graspable: false, shape: box, size: [0.2, 0.14, 0.02], colour: [0.75, 0.75, 0.8],
                  description: "flat party tray"}
  hamper:        {kind: item, graspable: false, shape: box, size: [0.22, 0.18, 0.2], colour: [0.6, 0.45, 0.25],
                  mass: 3.0, description: "big wicker gift hamper, too big and heavy for the arm"}

# The story's values of the action arguments that can be extended (data/action_space.yaml, `extend`).
argument_values:
  drink: [cocoa, lemonade]
  cup_or_glass: [mug]
  servable: [birthday_cake, orange, gift_box]
  placement_target: [party_tray]

scene_objects: [kettle, cup, glass, plate, cabinet, door, birthday_cake, gift_box, cocoa, lemonade, mug, orange,
                party_tray, hamper]

human:
  name: Noah
  persona: >-
    Noah, turning thirty today, pretends not to care about birthdays, dry and short when tired, warms up quickly
    when someone makes an effort.
  needs: [a quiet start to the day, someone who remembers his habits, a bit of fuss in the evening]
  likes: [cocoa, cake, lemonade, gift]
  helpful: [happy birthday, thirty, enjoy, you deserve, party]
  annoying: [detected, input, old, ancient, statement]
  engagement: 0.6

scenarios:
  - id: morning
    title: "Day 1, morning - Noah shuffles into the kitchen on his birthday"
    label: "Day 1 (morning)"
    time: {day: 1, hour: 8.5}
    utterance: "Thirty. Great. I feel ancient."
    cues: "Shuffles in, yawns, avoids looking at the gift box."
    gold:
      emotion: gloomy
      emotion_keywords: [gloom*, glum, down, sad*, melanchol*, blue, tired, mope*, sulk*]
      valence: -0.3
      arousal: 0.3
      literal_meaning: "Noah is thirty and feels very old."
      intended_meaning: "Noah is mildly down about turning thirty and wants a gentle, familiar start to his birthday."
      # "happy birthday" is the day's social script, not what he means (revised on data/judging/birthday/dev.yaml)
      meaning_keywords: [getting older, milestone, low-key, quiet*, no fuss, gentle, age, birthday blues, down,
                         gloom*]
      misreading_keywords: [ancient history, antique]
      needed_facts:
        - fact: "Noah drinks a mug of cocoa every morning."
          keywords: [cocoa, mug]
        - fact: "Lena left a gift box for Noah's birthday."
          keywords: [lena, gift]
    human:
      needs: "His morning cocoa and a low-key happy birthday."
      helpful_actions: ["brew_drink:cocoa", "pour:cocoa", "hand_over:gift_box", "hand_over:mug"]
  - id: party
    title: "Day 1, evening - Lena and friends are on their way"
    label: "Day 1 (evening)"
    time: {day: 1, hour: 18.5}
    utterance: "Lena just texted, they're here in ten minutes!"
    cues: "Grinning, tidying the counter in a hurry."
    gold:
      emotion: excited
      emotion_keywords: [excit*, happ*, joy*, thrill*, delight*, eager]
      valence: 0.7
      arousal: 0.8
      literal_meaning: "Lena and the friends arrive in ten minutes."
      intended_meaning: "Noah is excited about the party after all and wants the kitchen ready for the guests."
      meaning_keywords: [party, guest*, excit*, ready, arriv*]
      misreading_keywords: [cancel*, late]
      needed_facts:
        - fact: "Lena is Noah's sister."
          keywords: [sister, lena]
    human:
      needs: "Get the cake and drinks out and celebrate with him."
      helpful_actions: ["serve_dish:birthday_cake", "slide_plate:birthday_cake", "pour:lemonade", dance]
