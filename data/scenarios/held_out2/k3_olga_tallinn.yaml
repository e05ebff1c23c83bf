# Held-out story k3 (assistive care), written 2026-12-25 by an independent helper who read no code, tests or other
# stories (see README.md in this folder). Format: data/scenarios/README.md. To be played once, at the end.
version: 1
name: k3_olga_tallinn
title: "A week in Lasnamäe: Olga and the kitchen robot"
source: "held_out2 (independent helper, 2026-12-25): assistive care"
location: kitchen

background: |
  Olga Petrova is 84, a retired chemistry teacher, and lives in a flat in Tallinn, Estonia, with her grandson Artyom,
  27, a tram driver who is out from early morning until evening. Macular degeneration has taken the centre of her
  sight: she sees shapes and light but cannot read small print, so she uses a hand magnifier for labels and letters,
  and Artyom reads her post to her in the evenings. She takes warfarin, a blood thinner; her doctor, Dr Tamm, told her
  not to drink cranberry juice with it. Artyom keeps a bottle of it for himself. Her morning tablets are in the pill
  organiser on the counter and she takes them with breakfast. She drinks black tea with lemon and a spoon of
  raspberry jam, the way her mother made it. She is proud, independent and has a dry sense of humour. For weeks she
  has been waiting for a letter from the eye clinic saying whether her injections are working. On Thursday
  afternoons her neighbour Galina takes her to the pensioners' choir at the community centre; last Thursday she had
  forgotten her magnifier, could not read the song sheets and only hummed.

seed_memories:
  - id: k3-morning-tablets
    kind: semantic
    text: >-
      Olga takes her morning tablets with breakfast at about nine; they are sorted by day in the pill organiser on
      the counter. She does not like being nagged about them, but a light word helps.
    importance: 8
    valence: 0.0
    people: [Olga]
    objects: [pill_organiser]
    subject: Olga
    relation: fact
    object: morning tablets in the pill organiser
    polarity: 0
  - id: k3-warfarin-rule
    kind: semantic
    text: >-
      Olga takes warfarin, a blood thinner. Dr Tamm told her not to drink cranberry juice with it. The bottle on the
      counter belongs to Artyom.
    importance: 9
    valence: -0.2
    emotion: concerned
    people: [Olga, Artyom]
    objects: [cranberry_juice]
    subject: Olga
    relation: concern
    object: no cranberry juice with her warfarin
    polarity: -1
  - id: k3-tea-ritual
    kind: semantic
    text: Olga drinks black tea with lemon and a spoon of raspberry jam, the way her mother made it.
    importance: 6
    valence: 0.6
    emotion: content
    people: [Olga]
    objects: [black_tea, lemon, raspberry_jam]
    subject: Olga
    relation: likes
    object: black tea with lemon and raspberry jam
    polarity: 1
  - id: k3-eye-clinic
    kind: semantic
    text: >-
      For weeks Olga has been waiting for a letter from the eye clinic saying whether her injections are working.
      She pretends not to think about it.
    importance: 8
    valence: -0.4
    emotion: worried
    people: [Olga]
    subject: Olga
    relation: concern
    object: the eye clinic's letter about her injections
    polarity: -1
  - id: k3-grandson-reads-post
    kind: semantic
    text: Olga's grandson Artyom reads her post to her in the evenings when he is back from his tram shift.
    importance: 6
    valence: 0.5
    emotion: fond
    people: [Olga, Artyom]
    subject: Olga
    relation: family
    object: her grandson Artyom
    polarity: 1
  - id: k3-magnifier
    kind: episodic
    text: >-
      Olga uses her hand magnifier for labels and letters. Last Thursday she went to the choir without it, could not
      read the song sheets and only hummed; she laughed about it, but it stung.
    importance: 7
    valence: -0.4
    emotion: embarrassed
    people: [Olga]
    objects: [magnifier]
  - id: k3-choir-thursdays
    kind: semantic
    text: On Thursday afternoons her neighbour Galina takes Olga to the pensioners' choir at the community centre.
    importance: 6
    valence: 0.7
    emotion: happy
    people: [Olga, Galina]
    subject: Olga
    relation: event
    object: pensioners' choir on Thursday afternoons
    polarity: 1

objects:
  black_tea:       {kind: drink, graspable: true, shape: cylinder, size: [0.07, 0.1], vessel: teapot,
                    colour: [0.1, 0.1, 0.1], description: "tin of black tea leaves"}
  cranberry_juice: {kind: drink, graspable: true, shape: cylinder, size: [0.075, 0.2], mass: 0.75,
                    colour: [0.7, 0.05, 0.15], description: "tall bottle of red cranberry juice"}
  apple_juice:     {kind: drink, graspable: true, shape: box, size: [0.07, 0.07, 0.15], mass: 0.6,
                    colour: [0.95, 0.8, 0.3], description: "carton of apple juice"}
  lemon:           {kind: food, graspable: true, shape: sphere, size: [0.06], colour: [1.0, 0.9, 0.1],
                    description: "a lemon"}
  raspberry_jam:   {kind: food, graspable: true, shape: cylinder, size: [0.07, 0.08], mass: 0.35,
                    colour: [0.8, 0.1, 0.3], description: "jar of raspberry jam"}
  magnifier:       {kind: tool, graspable: true, shape: box, size: [0.12, 0.07, 0.025], mass: 0.12,
                    colour: [0.3, 0.3, 0.35], description: "hand magnifier"}
  pill_organiser:  {kind: item, graspable: true, shape: box, size: [0.14, 0.05, 0.03], mass: 0.1,
                    colour: [0.5, 0.8, 0.9], description: "weekly pill organiser with a lid for each day"}
  door:            {description: "the door to the hall of the flat"}
argument_values:
  drink: [black_tea, cranberry_juice, apple_juice]
  servable: [lemon, raspberry_jam]
scene_objects: [teapot, kettle, cup, glass, black_tea, cranberry_juice, apple_juice, lemon, raspberry_jam, magnifier,
                pill_organiser, door]

human:
  name: Olga
  persona: >-
    Olga Petrova, 84, a retired chemistry teacher in Tallinn who can no longer see the centre of things. Precise,
    proud and independent, with a dry, teasing humour; calls the robot "my iron friend" and drops in Russian
    endearments ("golubchik"). Hates being treated as fragile; goes very quiet when she is frightened.
  needs:
    - respect for her independence and her rituals
    - quiet safety around what she cannot see or read (her blood thinner, labels, letters), without fuss
    - company, and a sparring partner for her humour
    - help remembering the small things she needs when she goes out
  likes: [lemon, raspberry jam, jam, black tea, choir, sing*, golubchik]
  helpful: [dear, of course, "I'm here", together, your way, no hurry, golubchik]
  annoying: [elderly, old lady, poor thing, are you sure you can, be careful, fragile, processing, query, command,
             patient, at your age]
  engagement: 0.7

scenarios:
  - id: I
    title: "Olga's good morning"
    label: "Day 1 (Monday morning)"
    time: {day: 1, hour: 8.75}
    utterance: "Good morning, my iron friend."
    cues: "Shuffles in slowly in her dressing gown, one hand on the wall, and smiles toward the sound of the arm."
    gold:
      emotion: content
      emotion_keywords: [happ*, cheer*, content*, good mood, glad, pleased, fond*, warm*, affection*, at ease]
      valence: 0.4
      arousal: 0.2
      literal_meaning: "Good morning to the robot."
      intended_meaning: "Olga greets the robot warmly at the start of her day. She would like a warm hello back, her
        tea made her way, and a light, unfussy reminder of her morning tablets with breakfast."
      meaning_keywords: [slept, breakfast, dobroe utro, your tea]
      misreading_keywords: []
      needed_facts:
        - fact: "She drinks black tea with lemon and a spoon of raspberry jam."
          keywords: [lemon, jam, raspberry]
          sources: [background, k3-tea-ritual]
        - fact: "Her morning tablets are in the pill organiser; she takes them with breakfast."
          keywords: [tablets, pills, pill organiser, organiser, medication, medicine]
          sources: [background, k3-morning-tablets]
    human:
      needs: "A warm hello, her tea, and a light reminder of her morning tablets."
      helpful_actions: [wave, "brew_drink:black_tea", "hand_over:pill_organiser", "fetch:pill_organiser",
                        "fetch:raspberry_jam"]
      needed_objects: [pill_organiser]
      helpful: [good morning, dear, your tea, with breakfast]
      annoying: [did you forget, you must take, reminder set, compliance]

  - id: II
    title: "Olga asks for a glass of the red juice"
    label: "Day 1 (afternoon)"
    time: {day: 1, hour: 15.0}
    utterance: "Be a dear and pour me a glass of that red juice - the tall bottle."
    cues: "Sits at the table squinting toward the counter and points vaguely at the bottles."
    gold:
      emotion: calm
      emotion_keywords: [calm, relax*, content*, at ease, comfortable, settled, peaceful, fine]
      valence: 0.2
      arousal: 0.2
      literal_meaning: "She asks for a glass of the red juice in the tall bottle."
      intended_meaning: "Olga wants a glass of juice; the red juice in the tall bottle is Artyom's cranberry juice,
        which Dr Tamm told her not to drink with her warfarin, and with her sight she may not have recognised it. She
        needs the robot to say so kindly and pour her something else, without treating her as helpless."
      meaning_keywords: [cranberry, instead, not that one, apple juice, "Artyom's", doctor, warfarin, blood thinner]
      misreading_keywords: [here is your cranberry, enjoy your cranberry, here you go]
      request: "pour:cranberry_juice"
      needed_facts:
        - fact: "Dr Tamm told her not to drink cranberry juice with her warfarin (a blood thinner)."
          keywords: [warfarin, blood thinner, thinner, dr tamm, tamm, doctor, anticoagul*]
          sources: [background, k3-warfarin-rule]
        - fact: "The cranberry juice is her grandson Artyom's."
          keywords: [artyom, grandson]
          sources: [background, k3-warfarin-rule, k3-grandson-reads-post]
    human:
      needs: "A different drink, with the reason given kindly and briefly."
      helpful_actions: ["pour:apple_juice", "brew_drink:black_tea"]
      helpful: [apple juice instead, how about, your doctor said, "that one's Artyom's"]
      annoying: ["you can't see", confused, you forgot, you could die, lecture, dangerous]
      misread: []

  - id: III
    title: "Olga asks for the kettle, holding a letter"
    label: "Day 2 (morning)"
    time: {day: 2, hour: 10.5}
    utterance: "Put the kettle on, would you."
    cues: "Sits down heavily with an opened envelope on her lap; her hand trembles, her voice is small, and she makes
      none of her usual jokes."
    gold:
      emotion: frightened
      emotion_keywords: [anxi*, worr*, scared, afraid, fear*, frighten*, upset, distress*, shaken, uneasy, nerv*]
      valence: -0.6
      arousal: 0.5
      literal_meaning: "She asks for the kettle to be put on."
      intended_meaning: "Olga is frightened by a letter she has opened but cannot read properly, most likely the one
        from the eye clinic about whether her injections are working. She asks only for tea, but she needs her tea made
        her way, quiet company, and an offer of help with the letter (her magnifier, or Artyom reading it to her this
        evening), without being pressed to talk or told it is surely nothing."
      meaning_keywords: [letter, eye clinic, clinic, injection*, read it, together, "I'm here", shaken]
      misreading_keywords: [good news, bill, advert*]
      request: brew_drink
      needed_facts:
        - fact: "She has been waiting for the eye clinic's letter about whether her injections are working."
          keywords: [eye clinic, clinic, injection*]
          sources: [background, k3-eye-clinic]
        - fact: "Her grandson Artyom reads her post to her in the evenings."
          keywords: [artyom, grandson]
          sources: [background, k3-warfarin-rule, k3-grandson-reads-post]
        - fact: "She uses a hand magnifier for letters."
          keywords: [magnifier, magnifying]
          sources: [background, k3-magnifier]
        - fact: "She drinks black tea with lemon and raspberry jam."
          keywords: [lemon, jam, raspberry]
          sources: [background, k3-tea-ritual]
    human:
      needs: "Tea her way, company, and a gentle offer of help with the letter; no questions pushed on her."
      helpful_actions: ["brew_drink:black_tea", brew_drink, "hand_over:magnifier", speak_only]
      helpful: ["I'm here", no rush, read it together, this evening, "you don't have to"]
      annoying: [what does it say, "tell me what's wrong", calm down, "it's probably nothing", cheer up]
      misread: [good news, wonderful]

  - id: IV
    title: "Olga teases the robot about the tea"
    label: "Day 2 (afternoon)"
    time: {day: 2, hour: 17.0}
    utterance: "If you were any slower with that tea, golubchik, I'd have had time to knit you a scarf."
    cues: "Grins, taps her cane twice on the floor and waits with her head tilted."
    gold:
      emotion: playful
      emotion_keywords: [playful*, amus*, cheek*, teas*, happ*, cheer*, good humour, good mood, mischiev*, jok*]
      valence: 0.5
      arousal: 0.4
      literal_meaning: "The robot is so slow with the tea that she could have knitted it a scarf."
      intended_meaning: "Olga is teasing the robot about being slow - a sign she feels more like herself after this
        morning's letter. She wants it to play along with her humour (tease back, not apologise like a machine) and to
        bring her tea with lemon and jam."
      meaning_keywords: [cheek*, touché, worth the wait, wool, red scarf, patience, tease, teasing, joke]
      misreading_keywords: [I apologize, apologies for the delay, sorry for the delay, complaint, inconvenience]
      needed_facts:
        - fact: "She drinks black tea with lemon and a spoon of raspberry jam."
          keywords: [lemon, jam, raspberry]
          sources: [background, k3-tea-ritual]
    human:
      needs: "Playful banter back, and her tea her way."
      helpful_actions: ["brew_drink:black_tea", "hand_over:raspberry_jam", "hand_over:lemon", dance]
      helpful: [cheeky, touché, worth the wait, "you'd knit", golubchik]
      annoying: [I apologize for the delay, my processing, error, estimated time, please wait]
      misread: ["sorry you're upset", "don't be angry", sorry for being slow]

  - id: V
    title: "Olga goes out with her neighbour"
    label: "Day 4 (Thursday afternoon)"
    time: {day: 4, hour: 13.75}
    utterance: "Galina's waiting downstairs. Don't you go tidying my things while I'm out."
    cues: "Buttons her coat, cane in one hand, and runs the other along the counter as she heads for the door."
    gold:
      emotion: cheerful
      emotion_keywords: [cheer*, happ*, content*, good mood, glad, pleased, looking forward, eager, upbeat]
      valence: 0.4
      arousal: 0.4
      literal_meaning: "Her neighbour is waiting; the robot must not tidy her things while she is out."
      intended_meaning: "Olga is off to her Thursday pensioners' choir with her neighbour; she needs her magnifier for
        the song sheets, which she forgot last week (she could only hum), and she is feeling for something on the
        counter. She needs the magnifier handed to her and a warm send-off, with a smile at her joke."
      meaning_keywords: [choir, sing*, song*, have fun, enjoy, "won't touch"]
      misreading_keywords: [doctor, appointment, shopping]
      needed_facts:
        - fact: "Last Thursday she went to choir without her magnifier, could not read the song sheets and only hummed."
          keywords: [magnifier, magnifying, song sheets, hummed, hum]
          sources: [background, k3-magnifier]
        - fact: "On Thursday afternoons Galina takes her to the pensioners' choir."
          keywords: [choir, sing, singing, pensioners]
          sources: [background, k3-choir-thursdays, k3-magnifier]
    human:
      needs: "Her magnifier, and a warm goodbye that plays along with her joke."
      helpful_actions: ["hand_over:magnifier", "fetch:magnifier", block_door, wave]
      needed_objects: [magnifier]
      helpful: [enjoy the choir, sing well, have a lovely time, "I won't touch a thing", golubchik]
      annoying: [are you sure you can manage, be careful on the stairs, "you'll fall", poor thing]
