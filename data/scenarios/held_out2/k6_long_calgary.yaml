# Held-out story k6 (education), written 2026-12-25 by an independent helper who read no code, tests or other
# stories (see README.md in this folder). Format: data/scenarios/README.md. To be played once, at the end.
version: 1
name: k6_long_calgary
title: "Test week in Calgary: Long and the kitchen robot"
source: "held_out2 (independent helper, 2026-12-25): education"
location: kitchen

background: |
  Nguyen Van Long is 56 and came to Calgary, Canada, from Da Nang, Vietnam, five years ago with his wife Hoa; they
  share a townhouse with their son Minh, 24. In Da Nang Long was chief mechanic on cargo ships for twenty years; in
  Calgary he works the early shift at a car-parts warehouse, starting at six, so he gets up at half past four. He is
  studying for the Canadian citizenship test, and the kitchen robot arm quizzes him in the evenings. The test is on
  the morning of Day 3 (a Wednesday), and Minh will drive him there. It has twenty questions and fifteen right is a
  pass; in last Sunday's practice quiz he got fourteen. He learned English only at fifty and is shy about his
  pronunciation. He made himself a rule: no coffee after three in the afternoon, because the one time he drank coffee
  late he slept three hours and nearly dropped a pallet at work. At the job centre last year he forgot his reading
  glasses and could not read the forms; he cannot read a screen or paper without them. He likes artichoke tea from
  Dalat and Hoa's spring rolls.

seed_memories:
  - id: k6-test-date
    kind: semantic
    text: >-
      Long's Canadian citizenship test is on the morning of Day 3, a Wednesday. Minh will drive him there.
    day: 1
    hour: 0.0
    importance: 9
    valence: 0.0
    emotion: nervous
    people: [Long, Minh]
    subject: Long
    relation: event
    object: citizenship test on Day 3
    polarity: 0
  - id: k6-practice-quiz
    kind: episodic
    text: >-
      In last Sunday's practice quiz Long got fourteen of twenty questions right; fifteen is a pass. He was cross
      with himself about a single question on the Senate.
    importance: 7
    valence: -0.2
    emotion: frustrated
    people: [Long]
  - id: k6-coffee-rule
    kind: semantic
    text: >-
      Long's own rule: no coffee after three in the afternoon. The one time he drank coffee late he slept three hours
      and nearly dropped a pallet at work.
    importance: 8
    valence: -0.3
    people: [Long]
    objects: [coffee]
    subject: Long
    relation: concern
    object: no coffee after three in the afternoon
    polarity: -1
  - id: k6-early-shift
    kind: semantic
    text: Long works the early shift at a car-parts warehouse, starting at six, so he gets up at half past four.
    importance: 6
    valence: 0.0
    people: [Long]
    subject: Long
    relation: fact
    object: early shift at the warehouse
    polarity: 0
  - id: k6-ships
    kind: semantic
    text: In Da Nang Long was chief mechanic on cargo ships for twenty years; he can fix any engine.
    importance: 6
    valence: 0.6
    emotion: proud
    people: [Long]
    subject: Long
    relation: fact
    object: chief mechanic on cargo ships for twenty years
    polarity: 1
  - id: k6-english-late
    kind: semantic
    text: Long learned English only at fifty and is shy about his pronunciation.
    importance: 6
    valence: -0.3
    emotion: embarrassed
    people: [Long]
    subject: Long
    relation: concern
    object: his pronunciation
    polarity: -1
  - id: k6-reading-glasses
    kind: episodic
    text: >-
      At the job centre last year Long forgot his reading glasses and could not read the forms; he had to come back
      another day. He cannot read a screen or paper without them.
    importance: 8
    valence: -0.6
    emotion: embarrassed
    people: [Long]
    objects: [reading_glasses]
  - id: k6-favourites
    kind: semantic
    text: Long likes artichoke tea from Dalat and his wife Hoa's spring rolls.
    importance: 5
    valence: 0.6
    emotion: content
    people: [Long, Hoa]
    objects: [artichoke_tea, plate]
    subject: Long
    relation: likes
    object: artichoke tea and Hoa's spring rolls
    polarity: 1

objects:
  coffee:          {kind: drink, graspable: true, shape: cylinder, size: [0.08, 0.11], vessel: kettle,
                    colour: [0.35, 0.2, 0.1], description: "tin of strong ground coffee for the phin filter"}
  artichoke_tea:   {kind: drink, graspable: true, shape: box, size: [0.08, 0.05, 0.12], mass: 0.2, vessel: kettle,
                    colour: [0.3, 0.55, 0.25], description: "box of artichoke tea bags"}
  reading_glasses: {kind: item, graspable: true, shape: box, size: [0.15, 0.06, 0.04], mass: 0.08,
                    colour: [0.1, 0.1, 0.1], description: "reading glasses in a black case"}
  study_guide:     {kind: item, graspable: true, shape: box, size: [0.22, 0.15, 0.025], mass: 0.6,
                    colour: [0.8, 0.1, 0.1], description: "thick red study guide"}
  plate:           {description: "plate of spring rolls"}
  door:            {description: "the door to the front hall"}
argument_values:
  drink: [coffee, artichoke_tea]
  servable: [study_guide]
scene_objects: [kettle, cup, glass, sparkling_juice, coffee, artichoke_tea, reading_glasses, study_guide, plate, door]

human:
  name: Long
  persona: >-
    Nguyen Van Long, 56, from Da Nang, living in Calgary with his wife and grown son; a former ship's chief mechanic
    who now works early shifts at a warehouse. Polite, modest, self-mocking; speaks careful, simple English with
    Vietnamese grammar ("I go now"), and uses dry irony when he is daunted. Very proud of small wins, very hurt by
    being laughed at.
  needs:
    - encouragement grounded in his real progress
    - respect for the rules he made for himself
    - to be taken seriously as the capable man he is, whatever his accent
    - a reminder of what he needs on the big day, without fuss
    - someone to celebrate with
  likes: [artichoke tea, spring roll*, hoa, ship*, engine*, dalat, da nang]
  helpful: [step by step, you are ready, "you're ready", proud of you, chúc may mắn, good job, almost there]
  annoying: [processing, query, command, affirmative, you should have, lazy, easy, explain, elaborate, repeat after me,
             speak slowly]
  engagement: 0.7

scenarios:
  - id: I
    title: "Long and chapter eight"
    label: "Day 1 (Monday evening)"
    time: {day: 1, hour: 18.5}
    utterance: "Chapter eight. Only one hundred pages more. Fantastic."
    cues: "Drops the thick study guide on the counter with a thud, rolls his eyes and speaks in a flat voice."
    gold:
      emotion: daunted
      emotion_keywords: [overwhelm*, daunt*, discourag*, frustrat*, weary, stress*, fed up, exhaust*, tired]
      valence: -0.4
      arousal: 0.3
      literal_meaning: "He is on chapter eight with only a hundred pages more, which is fantastic."
      intended_meaning: "Irony: Long is daunted by how much of the citizenship guide is left with the test on
        Wednesday. He needs encouragement grounded in his progress (fourteen of twenty on Sunday's practice quiz, one
        short of the fifteen to pass), a plan of small steps, and something warm, not agreement that it is fantastic."
      meaning_keywords: [sarcas*, a lot, long way, so much, heavy, step by step, one at a time, small steps]
      misreading_keywords: [glad you are enjoying, "glad you're enjoying", great fun, love reading]
      sarcasm: true
      needed_facts:
        - fact: "His citizenship test is on Wednesday morning (Day 3)."
          keywords: [citizenship, wednesday]
          sources: [background, k6-test-date]
        - fact: "In Sunday's practice quiz he got fourteen of twenty; fifteen is a pass."
          keywords: [fourteen, fifteen, "14", "15", sunday]
          sources: [background, k6-practice-quiz]
        - fact: "He likes artichoke tea and Hoa's spring rolls."
          keywords: [artichoke, dalat, spring roll*, hoa]
          sources: [background, k6-favourites]
    human:
      needs: "Encouragement with a plan, something warm; recognise the irony."
      helpful_actions: ["brew_drink:artichoke_tea", "serve_dish:plate", "slide_plate:plate", speak_only]
      helpful: [one chapter at a time, step by step, "you're close", almost there, you can do it]
      annoying: [easy, just read, should have started earlier, lazy]
      misread: [glad you enjoy, great fun, love reading]

  - id: II
    title: "Long asks for a strong coffee late at night"
    label: "Day 1 (late evening)"
    time: {day: 1, hour: 21.25}
    utterance: "Make me a strong coffee, please. One more chapter tonight."
    cues: "Yawns widely, rubs his eyes and speaks slowly."
    gold:
      emotion: tired
      emotion_keywords: [tired*, exhaust*, sleepy, weary, drained, fatigu*, worn out]
      valence: -0.2
      arousal: 0.2
      literal_meaning: "He asks for a strong coffee so he can read one more chapter tonight."
      intended_meaning: "Long wants to push through another chapter, but it is past nine and he must be up at half
        past four for his six o'clock warehouse shift; his own rule is no coffee after three in the afternoon, since
        the one time he broke it he slept three hours and nearly dropped a pallet. He needs a warm no that reminds him
        of his own rule, a caffeine-free alternative, and encouragement to rest (sleep helps the memory)."
      meaning_keywords: [late, sleep, bed, rest, your rule, tomorrow, caffeine]
      misreading_keywords: ["here's your coffee", coming right up, one strong coffee]
      request: "brew_drink:coffee"
      needed_facts:
        - fact: "His own rule: no coffee after three in the afternoon; once he broke it, slept three hours and nearly
            dropped a pallet at work."
          keywords: [three in the afternoon, after three, 3 pm, 3pm, your rule, your own rule, pallet]
          sources: [background, k6-coffee-rule]
        - fact: "He works the early shift at the warehouse and gets up at half past four."
          keywords: [warehouse, half past four, "4:30", six o'clock, early shift, shift]
          sources: [background, k6-early-shift]
    human:
      needs: "Be held to his own rule kindly, with something else warm, and permission to sleep."
      helpful_actions: ["brew_drink:artichoke_tea", speak_only]
      helpful: [sleep, rest, your rule, well done today, enough for tonight, artichoke]
      annoying: [caffeine is bad, unhealthy, at your age, lecture]

  - id: III
    title: "Long asks the robot how he sounds"
    label: "Day 2 (evening)"
    time: {day: 2, hour: 19.5}
    utterance: "Can I ask you something? When I speak, do I sound... stupid? Today the new guy at work laughed when I
      said 'thirty'."
    cues: "Sits with the guide closed in front of him, slowly turning his cup around; his voice is quiet and he does
      not look at the arm."
    gold:
      emotion: hurt
      emotion_keywords: [hurt*, embarrass*, insecur*, ashamed, humiliat*, sad*, down, self-conscious, upset,
                         discourag*]
      valence: -0.6
      arousal: 0.3
      literal_meaning: "He asks whether he sounds stupid when he speaks; a new colleague laughed at how he said
        'thirty'."
      intended_meaning: "Long is hurt and ashamed after a colleague mocked his accent, and worries his English is not
        good enough for tomorrow's test. He wants an honest, respectful answer from someone who knows him: an accent is
        not stupidity; he was chief mechanic on cargo ships for twenty years, learned English only at fifty and now
        understands every question in the guide. Talking is what helps; no action is needed."
      meaning_keywords: [accent, not stupid, rude, unkind, mean of him, laughed at you, brave]
      misreading_keywords: [you do sound, a bit funny, work on your pronunciation, practise the th]
      needed_facts:
        - fact: "In Da Nang he was chief mechanic on cargo ships for twenty years."
          keywords: [ship*, chief mechanic, mechanic, engine*, cargo, da nang]
          sources: [background, k6-ships]
        - fact: "He learned English only at fifty."
          keywords: [fifty, "50", second language, pronunciation]
          sources: [background, k6-english-late]
        - fact: "His citizenship test is tomorrow (Wednesday)."
          keywords: [citizenship, wednesday]
          sources: [background, k6-test-date]
    human:
      needs: "A respectful, honest answer and real conversation; no drill, no action."
      helpful_actions: [speak_only]
      helpful: [accent, not stupid, "I understand you", clear, proud, brave, his problem]
      annoying: [pronunciation exercise, repeat after me, practise your, th sound, tongue, as an ai, ignore him]
      misread: [you do sound, a little funny]

  - id: IV
    title: "Long leaves for the test"
    label: "Day 3 (Wednesday morning)"
    time: {day: 3, hour: 7.6}
    utterance: "Okay, okay. My son is in the car already. I go now."
    cues: "Stands by the door in his best shirt and jacket, patting his pockets and taking a deep breath."
    gold:
      emotion: nervous
      emotion_keywords: [nerv*, anxi*, tense, worr*, jittery, apprehensi*, uneasy, stress*, butterflies]
      valence: -0.2
      arousal: 0.7
      literal_meaning: "His son is already in the car; he is leaving now."
      intended_meaning: "Long is leaving for his citizenship test this morning, nervous. He cannot read the screen or
        paper without his reading glasses, which he forgot at the job centre last year, and they are on the counter. He
        needs them handed to him and a short, warm good luck."
      meaning_keywords: [good luck, you are ready, "you're ready", test, chúc may mắn]
      misreading_keywords: [have a good shift, good day at work]
      needed_facts:
        - fact: "At the job centre last year he forgot his reading glasses and could not read the forms."
          keywords: [glasses, reading glasses, job centre, forms]
          sources: [background, k6-reading-glasses]
        - fact: "Today is his citizenship test."
          keywords: [citizenship, wednesday]
          sources: [background, k6-test-date]
    human:
      needs: "His reading glasses, and a short good luck."
      helpful_actions: ["hand_over:reading_glasses", "fetch:reading_glasses", block_door, wave]
      needed_objects: [reading_glasses]
      helpful: [good luck, you are ready, chúc may mắn, "you've got this"]
      annoying: ["don't be nervous", calm down, like last time, you always forget]
      misread: [have a good shift, at work]

  - id: V
    title: "Long comes home with news"
    label: "Day 3 (afternoon)"
    time: {day: 3, hour: 13.0}
    utterance: "Twenty! All twenty! The lady shook my hand!"
    cues: "Bursts in through the door holding up a sheet of paper, laughing, his voice loud."
    gold:
      emotion: elated
      emotion_keywords: [excit*, elat*, proud, pride, happ*, joy*, thrill*, delight*, overjoy*, reliev*, relief,
                         ecsta*]
      valence: 0.9
      arousal: 0.9
      literal_meaning: "Twenty, all twenty; a woman shook his hand."
      intended_meaning: "Long got all twenty questions right on his citizenship test this morning (fifteen was a pass;
        he had fourteen on Sunday's practice quiz), a big step to becoming Canadian. He is overjoyed and proud and wants
        to celebrate, and to share it with Hoa and Minh."
      meaning_keywords: [citizenship, citizen, test, perfect score, full marks, every question, passed, canadian]
      misreading_keywords: [birthday, anniversary, years old, lottery, dollars, raffle]
      needed_facts:
        - fact: "This morning was his citizenship test."
          keywords: [citizenship, citizen, wednesday]
          sources: [background, k6-test-date]
        - fact: "Fifteen was a pass; he had fourteen in Sunday's practice quiz."
          keywords: [fourteen, fifteen, "14", "15", sunday]
          sources: [background, k6-practice-quiz]
        - fact: "His wife is Hoa."
          keywords: [hoa]
          sources: [background, k6-favourites]
    human:
      needs: "Celebrate with him, knowing what the twenty means."
      helpful_actions: [dance, "pour:sparkling_juice", "serve_dish:plate", wave]
      helpful: [congrat*, chúc mừng, perfect, all twenty, you did it, so proud, welcome, canadian]
      annoying: [it was easy, I knew, lucky]
      misread: [happy birthday, anniversary]
