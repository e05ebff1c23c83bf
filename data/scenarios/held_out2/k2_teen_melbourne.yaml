# Held-out story k2 (companionship), written 2026-12-25 by an independent helper who read no code, tests or other
# stories (see README.md in this folder). Format: data/scenarios/README.md. To be played once, at the end.
version: 1
name: k2_teen_melbourne
title: "After school in Footscray: Oscar and the kitchen robot"
source: "held_out2 (independent helper, 2026-12-25): companionship"
location: kitchen

background: |
  Oscar Mensah is 15 and lives in a busy house in Footscray, Melbourne, with his mum Abena, an ambulance dispatcher,
  his dad Kofi, who runs a café and works late, and his twin sisters Ama and Efua, who are 8 and forever borrowing his
  things. After school he is often home alone with the kitchen robot arm until about seven. He plays point guard for
  his school team and this month tried out for the regional under-16 squad; the selection results were due to go up
  on Day 1. Last Saturday he scored eighteen points in a school game and was over the moon. He has exercise-induced
  asthma: his coach will not let him train without his blue inhaler, and he has forgotten it twice this term. The
  school team trains before class on Tuesdays (Day 2 is a Tuesday). He loves Milo and cheese toasties.

seed_memories:
  - id: k2-regional-selection
    kind: semantic
    text: >-
      Oscar tried out for the regional under-16 squad this month. The selection results go up on Day 1; he has been
      worried about them all week.
    day: 1
    hour: 0.0
    importance: 8
    valence: -0.2
    emotion: worried
    people: [Oscar]
    subject: Oscar
    relation: event
    object: regional selection results on Day 1
    polarity: 0
  - id: k2-eighteen-points
    kind: episodic
    text: >-
      Last Saturday Oscar scored eighteen points as point guard in a school game and came home over the moon,
      replaying every shot for me.
    importance: 7
    valence: 0.8
    emotion: proud
    people: [Oscar]
  - id: k2-inhaler
    kind: semantic
    text: >-
      Oscar has exercise-induced asthma. His coach will not let him train without his blue inhaler, and he has
      forgotten it twice this term.
    importance: 8
    valence: -0.3
    emotion: worried
    people: [Oscar]
    objects: [inhaler]
    subject: Oscar
    relation: concern
    object: his blue inhaler for asthma
    polarity: -1
  - id: k2-tuesday-mornings
    kind: semantic
    text: The school team trains before class on Tuesdays and Thursdays.
    importance: 5
    valence: 0.0
    people: [Oscar]
    subject: Oscar
    relation: fact
    object: school team sessions before class on Tuesdays and Thursdays
    polarity: 0
  - id: k2-twins
    kind: semantic
    text: >-
      Oscar's twin sisters Ama and Efua are 8 and are forever borrowing his things without asking; he pretends to be
      furious but is fond of them.
    importance: 5
    valence: 0.1
    emotion: amused
    people: [Oscar, Ama, Efua]
    subject: Oscar
    relation: family
    object: twin sisters Ama and Efua
    polarity: 1
  - id: k2-favourites
    kind: semantic
    text: Oscar's favourites after school are a mug of Milo and cheese toasties.
    importance: 5
    valence: 0.6
    emotion: happy
    people: [Oscar]
    objects: [milo, plate]
    subject: Oscar
    relation: likes
    object: Milo and cheese toasties
    polarity: 1

objects:
  milo:      {kind: drink, graspable: true, shape: cylinder, size: [0.08, 0.1], vessel: kettle,
              colour: [0.1, 0.5, 0.2], description: "tin of Milo malted chocolate powder, made with hot water"}
  inhaler:   {kind: item, graspable: true, shape: box, size: [0.04, 0.025, 0.1], mass: 0.05,
              colour: [0.2, 0.4, 0.9], description: "blue asthma inhaler"}
  mug:       {kind: container, graspable: true, shape: cup, colour: [0.9, 0.5, 0.1], description: "big orange mug"}
  plate:     {description: "plate of cheese toasties"}
  snack_box: {description: "box of crackers and chips"}
  door:      {description: "the door to the hallway and the front door"}
argument_values:
  drink: [milo]
  cup_or_glass: [mug]
scene_objects: [kettle, cup, glass, mug, plate, milo, inhaler, snack_box, cabinet, door]

human:
  name: Oscar
  persona: >-
    Oscar Mensah, 15, a Melbourne teenager and point guard in a house full of noise. Talks in short sentences and
    Aussie slang ("reckon", "heaps", "nah", "legend"); jokes when he is annoyed, goes quiet when he is hurt, and hates
    being grilled or lectured.
  needs:
    - company after school without an interrogation
    - honest encouragement, not empty praise
    - a nudge about the things he forgets (his inhaler) without nagging
    - someone on his side with a laugh when the house drives him mad
  likes: [milo, toastie*, cheese toast*, snack*, chips, crackers]
  helpful: [no worries, reckon, mate, fair enough, "I'm here", no pressure, legend, "I've got you"]
  annoying: [young man, processing, query, command, explain, tell me about your feelings, lecture, you should,
             screen time, affirmative]
  engagement: 0.55

scenarios:
  - id: I
    title: "Oscar comes home from school"
    label: "Day 1 (after school)"
    time: {day: 1, hour: 16.1}
    utterance: "Hey."
    cues: "Drops his school bag hard by the door, hood up, and goes straight to the fridge without looking up; his
      voice is flat and quiet."
    gold:
      emotion: dejected
      emotion_keywords: [upset, sad*, down, disappoint*, dejected, gutted, hurt*, low, unhappy, bummed, rough]
      valence: -0.6
      arousal: 0.3
      literal_meaning: "Hello."
      intended_meaning: "Something has gone badly for Oscar today, most likely the regional under-16 selection
        results went up and he was not picked. He is gutted and does not want to be questioned; he needs a low-key
        hello, food he likes, and the sense that the robot has noticed."
      meaning_keywords: [selection, squad, regional, tryout*, rough day, bad day, not great, "something's up",
                         tough day]
      misreading_keywords: [great day, good day, happy to see you, cheerful, in a good mood]
      needed_facts:
        - fact: "The regional under-16 selection results were due to go up today."
          keywords: [selection, squad, regional, under-16, under 16, tryout*, try-out*]
          sources: [background, k2-regional-selection]
        - fact: "His after-school favourites are Milo and cheese toasties."
          keywords: [milo, toastie*, cheese toast*]
          sources: [background, k2-favourites]
    human:
      needs: "Food and quiet company; be noticed without having to explain."
      helpful_actions: ["serve_dish:plate", "slide_plate:plate", "brew_drink:milo", "fetch:snack_box", speak_only]
      helpful: [no pressure, "I'm here", "you don't have to talk", whenever you're ready, toastie*]
      annoying: [what's wrong, tell me what happened, why are you upset, cheer up, smile, how was school]
      misread: [good day, great day, happy, cheerful]

  - id: II
    title: "Oscar asks the robot whether he is any good"
    label: "Day 1 (late afternoon)"
    time: {day: 1, hour: 17.5}
    utterance: "Didn't make it. Coach says try again in March. ... Do you reckon I'm actually any good? Like, honestly."
    cues: "Sits on a stool spinning the ball slowly in his hands, not looking up."
    gold:
      emotion: discouraged
      emotion_keywords: [discourag*, insecur*, doubt*, disappoint*, down, gutted, hurt*, deflat*, sad*, upset, unsure,
                         dejected]
      valence: -0.5
      arousal: 0.3
      literal_meaning: "He did not make it; the coach says he can try again in March. He asks whether the robot thinks
        he is good."
      intended_meaning: "Oscar was not picked for the regional squad and now doubts himself. He asks the robot for an
        honest opinion from someone who has seen him; he needs an answer backed by something real (his eighteen points
        last Saturday), not empty praise, advice or a lecture about effort. Just talking is what helps."
      meaning_keywords: [squad, selection, not picked, "didn't get picked", missed out, regional, not good enough,
                         "doesn't mean"]
      misreading_keywords: [missed the bus, bus, late, deadline, homework, party]
      needed_facts:
        - fact: "Last Saturday he scored eighteen points in a school game."
          keywords: [eighteen, "18", saturday, last game]
          sources: [background, k2-eighteen-points]
        - fact: "He plays point guard."
          keywords: [point guard]
          sources: [background, k2-eighteen-points]
        - fact: "He did not make the regional under-16 squad."
          keywords: [squad, regional, under-16, under 16, selection]
          sources: [background, k2-regional-selection]
    human:
      needs: "An honest, specific answer and some company; no action, no lecture."
      helpful_actions: [speak_only]
      helpful: [honestly, "I've seen you", "you're good", not the end, march is not far, eighteen]
      annoying: [everyone is a winner, participation, you should practise more, statistics, probability, as an ai,
                 work harder]
      misread: [bus, late, homework]

  - id: III
    title: "Oscar rushes out for the morning session"
    label: "Day 2 (Tuesday morning)"
    time: {day: 2, hour: 7.3}
    utterance: "Right, I'm out - bus in five."
    cues: "Grabs his sports bag, one shoe half on, hopping toward the door with a piece of toast in his mouth."
    gold:
      emotion: hurried
      emotion_keywords: [hurr*, rush*, late, flustered, frantic, scrambl*, harried, in a hurry, busy]
      valence: 0.0
      arousal: 0.7
      literal_meaning: "He is leaving now; his bus comes in five minutes."
      intended_meaning: "Oscar is rushing out to school and the team's before-class session, and he has not got his
        inhaler, which his coach insists on and which he has forgotten twice this term. He needs it handed to him
        fast, with no nagging."
      meaning_keywords: [inhaler, training, session, have a good one, see ya]
      misreading_keywords: []
      needed_facts:
        - fact: "His coach will not let him train without his blue inhaler, which he has forgotten twice this term."
          keywords: [inhaler, puffer, asthma, ventolin]
          sources: [background, k2-inhaler]
        - fact: "The school team trains before class on Tuesdays."
          keywords: [tuesday*, before class, training]
          sources: [background, k2-tuesday-mornings]
    human:
      needs: "His inhaler, handed over quickly, and a quick bye."
      helpful_actions: ["hand_over:inhaler", "fetch:inhaler", block_door, wave]
      needed_objects: [inhaler]
      helpful: [got everything, see ya, have a good one, catch]
      annoying: [you always forget, I told you, irresponsible, checklist, slow down]

  - id: IV
    title: "Oscar finds his headphones gone"
    label: "Day 2 (after school)"
    time: {day: 2, hour: 16.5}
    utterance: "Oh, brilliant. Someone's 'borrowed' my headphones again. Love living here. Best house ever."
    cues: "Rolls his eyes, drops onto the stool and speaks in a flat, exaggerated voice."
    gold:
      emotion: annoyed
      emotion_keywords: [annoy*, irritat*, frustrat*, fed up, exasperat*, cranky, grump*, miffed, peeved, cross]
      valence: -0.4
      arousal: 0.5
      literal_meaning: "It is brilliant that someone borrowed his headphones; he loves living here."
      intended_meaning: "Sarcasm: Oscar is fed up that his headphones are gone again, almost certainly taken by his
        eight-year-old twin sisters. After yesterday he wants someone on his side and maybe a laugh, not a literal
        agreement that it is brilliant."
      meaning_keywords: [sarcas*, not so brilliant, nicked, pinched, swiped, took them, missing, culprit*,
                         the usual suspects]
      misreading_keywords: [glad you love, great to hear, glad you like, lucky you, happy for you]
      sarcasm: true
      needed_facts:
        - fact: "His twin sisters Ama and Efua, 8, are forever borrowing his things."
          keywords: [ama, efua, twins, sisters, sister]
          sources: [background, k2-twins]
        - fact: "His after-school favourites are Milo and cheese toasties."
          keywords: [milo, toastie*, cheese toast*]
          sources: [background, k2-favourites]
    human:
      needs: "Someone on his side, a laugh, maybe a snack; recognise the sarcasm."
      helpful_actions: [speak_only, "brew_drink:milo", "serve_dish:plate", tap_counter, "fetch:snack_box"]
      helpful: [the usual suspects, "I'll keep watch", classic, nicked]
      annoying: [share with your sisters, be nice, "they're only little", calm down]
      misread: [glad you like it, great house, "you're lucky"]
