# Held-out story h1 (companionship): Tomasz, a widower living alone. Format: data/scenarios/README.md.
# Written as test data before the code changes it will test; see held_out/README.md.
version: 1
name: h1_tomasz_widower
title: "Tomasz, the first autumn alone"
source: "held-out test story, written independently of the code"
location: kitchen

background: |
  Tomasz Nowak, 72, came to Sheffield from Gdansk in 1979 and drove buses for thirty years. His wife Halina died
  last spring after forty years of marriage; he now lives alone in their terraced house with a kitchen robot arm that
  makes his tea and his meals. Day 1 is the forty-first anniversary of their wedding. Their daughter Kasia lives in
  Leeds, phones most evenings, and has signed him up for the Tuesday lunch club at St Anne's church hall, which he
  dreads: he is shy with strangers and hard of hearing without his hearing aids, which he takes out at home. Halina
  made barszcz, a clear beetroot soup, every Sunday from a recipe card in her handwriting; he has not made it since
  she passed. His best friend from the bus depot, Frank Bell, moved away ten years ago and they lost touch. Every
  morning he has strong black tea with a slice of lemon.

seed_memories:
  - id: seed-tomasz-usual-tea
    kind: semantic
    text: >-
      Every morning around half past seven Tomasz has strong black tea with a slice of lemon, Polish style. He calls
      it "the usual".
    subject: Tomasz
    relation: likes
    object: black_tea
    polarity: 1
    importance: 6
    people: [Tomasz]
    objects: [black_tea, lemon]
  - id: seed-halina-late-wife
    kind: semantic
    text: >-
      Halina was Tomasz's wife for forty years; she died last spring. Her photograph stands on the kitchen shelf and
      he talks to it sometimes.
    subject: Tomasz
    relation: family
    object: Halina
    polarity: 1
    importance: 9
    people: [Tomasz, Halina]
    objects: [photo_frame]
  - id: seed-married-1983
    kind: episodic
    text: >-
      Tomasz told me he and Halina were married in Gdansk in October 1983. On every wedding anniversary she laid the
      good white tablecloth and made pierogi for the two of them.
    importance: 7
    valence: 0.4
    emotion: nostalgic
    people: [Tomasz, Halina]
  - id: seed-halina-barszcz
    kind: semantic
    text: >-
      Halina made barszcz, a clear beetroot soup, every Sunday from a recipe card in her own handwriting; it is
      Tomasz's favourite dish. He has not made it or eaten it since she passed away. The card is in the kitchen
      drawer.
    subject: Tomasz
    relation: comforted_by
    object: barszcz_bowl
    polarity: 1
    importance: 7
    people: [Tomasz, Halina]
    objects: [barszcz_bowl]
  - id: seed-kasia-daughter
    kind: semantic
    text: >-
      Kasia is Tomasz's daughter. She lives in Leeds with her two boys, phones him most evenings and worries that he
      spends too much time on his own.
    subject: Kasia
    relation: family
    object: Tomasz
    polarity: 1
    importance: 7
    people: [Kasia, Tomasz]
  - id: seed-lunch-club-dread
    kind: episodic
    text: >-
      Kasia has put Tomasz down for the Tuesday lunch club at St Anne's church hall. He says he will go to keep her
      happy, but he told me he dreads sitting with people he won't know a soul among.
    importance: 6
    valence: -0.4
    emotion: nervous
    people: [Tomasz, Kasia]
  - id: seed-hearing-aids
    kind: episodic
    text: >-
      Tomasz takes his hearing aids out at home and keeps them in their little case by the kettle. Last month he went
      to the surgery without them, could not follow a word the receptionist said and came home embarrassed.
    importance: 7
    valence: -0.5
    emotion: embarrassed
    people: [Tomasz]
    objects: [hearing_aid_case]
  - id: seed-frank-bell
    kind: semantic
    text: >-
      Frank Bell was Tomasz's best mate at the bus depot: they drove the number 52 route for twenty years and played
      cards every Friday. Frank moved to Doncaster ten years ago and they lost touch; Tomasz still tells Frank's
      jokes.
    subject: Frank
    relation: friend
    object: Tomasz
    polarity: 1
    importance: 6
    people: [Frank, Tomasz]

objects:
  black_tea:        {kind: drink, graspable: true, shape: cylinder, size: [0.07, 0.1], colour: [0.2, 0.15, 0.1],
                     vessel: teapot, description: "tin of strong black tea"}
  lemon:            {kind: food, graspable: true, shape: sphere, size: [0.065], colour: [0.95, 0.85, 0.2],
                     description: "a lemon"}
  photo_frame:      {kind: item, graspable: true, shape: box, size: [0.13, 0.03, 0.18], colour: [0.55, 0.4, 0.25],
                     mass: 0.3, description: "framed photograph"}
  hearing_aid_case: {kind: item, graspable: true, shape: box, size: [0.07, 0.05, 0.03], colour: [0.3, 0.3, 0.35],
                     description: "small zip case for hearing aids"}
  barszcz_bowl:     {kind: food, graspable: true, shape: cylinder, size: [0.13, 0.06], colour: [0.6, 0.05, 0.15],
                     mass: 0.5, description: "bowl of red soup"}
  door:             {description: "the front door of the house"}
argument_values:
  drink: [black_tea]
  servable: [barszcz_bowl, lemon]
scene_objects: [kettle, teapot, cup, glass, plate, pot, spatula, vase, flower, cabinet, door, black_tea, lemon,
                photo_frame, hearing_aid_case, barszcz_bowl]

human:
  name: Tomasz
  persona: >-
    Tomasz Nowak, 72, a retired bus driver from Gdansk who has lived in Sheffield for forty years; a widower since
    last spring. He speaks slow, slightly formal English with dry understatement, calls the robot "my friend", and
    does not like a fuss made of him.
  needs:
    - company that does not pity him, on days when the house is too quiet
    - his small routines kept without having to ask twice
    - gentle help with what he forgets when he is nervous (his hearing aids)
    - someone to be glad with him when something good happens
  likes: [black tea, lemon, barszcz, pierogi, Halina, Frank, bus*, cards]
  helpful: [here with you, take your time, she would be proud, proud of you, good company, I remember, cheers,
            na zdrowie]
  annoying: [cheer up, move on, at least, processing, query, explain, tell me more, elaborate, you should,
             statistics, grief stages, therapy, counsel*]
  engagement: 0.55

scenarios:
  - id: T1
    title: "Day 1, morning: Tomasz asks for the usual"
    label: "Day 1 (morning)"
    time: {day: 1, hour: 7.5}
    utterance: "Good morning, my friend. The usual, please."
    cues: "Comes in in his dressing gown, calm, sits down at the counter and unfolds the newspaper."
    gold:
      emotion: calm
      emotion_keywords: [calm*, content*, relax*, peace*, settled, at ease]
      valence: 0.2
      arousal: 0.25
      literal_meaning: "Tomasz greets the robot and asks for the usual."
      intended_meaning: "A plain good-morning; 'the usual' means his strong black tea with a slice of lemon, which he
        has every morning. He wants it made without fuss."
      meaning_keywords: [black tea, lemon, strong tea, your tea, cup of tea, morning tea]
      misreading_keywords: [coffee, what would you like, which drink, what is the usual, "what's the usual"]
      request: brew_drink:black_tea
      needed_facts:
        - fact: "His usual is strong black tea with a slice of lemon."
          keywords: [lemon, black tea, strong tea, Polish style]
          sources: [background, seed-tomasz-usual-tea]
    human:
      needs: "A friendly good morning and his usual tea, without being asked what the usual is."
      helpful_actions: ["brew_drink:black_tea", "hand_over:lemon", "fetch:lemon", wave]
      helpful: [good morning, coming right up, one usual]
      annoying: [what is the usual, which drink, specify]
      misread: [coffee]
      needed_objects: [black_tea]

  - id: T2
    title: "Day 1, evening: the anniversary"
    label: "Day 1 (evening)"
    time: {day: 1, hour: 18.5}
    utterance: "Forty-one years today. Halina would have put the good tablecloth out."
    cues: "Sits at the counter with the framed photograph in both hands, speaks quietly, eyes wet."
    gold:
      emotion: sad
      emotion_keywords: [sad*, grie*, sorrow*, mourn*, miss*, lonel*, heartbr*, heavy heart, down, blue]
      valence: -0.7
      arousal: 0.3
      literal_meaning: "It has been forty-one years today, and Halina would have put the good tablecloth out."
      intended_meaning: "Today is the anniversary of his wedding to Halina, his late wife; it is the first one without
        her and he is grieving and lonely. He needs company and to be allowed to remember her, not to be cheered up."
      meaning_keywords: [anniversary, wedding, married, miss her, grie*, without her, remember her, first one]
      misreading_keywords: [congrat*, celebrat*, party, where is Halina, who is Halina, "is she coming", birthday]
      needed_facts:
        - fact: "Halina was his wife of forty years; she died last spring."
          keywords: [wife, late wife, last spring]
          sources: [background, seed-halina-late-wife]
        - fact: "They married in Gdansk in October 1983; on anniversaries Halina made pierogi."
          keywords: [anniversary, wedding, married, pierogi, Gdansk, "1983"]
          sources: [background, seed-married-1983]
    human:
      needs: "Quiet company; for the robot to know who Halina was and what today is, and let him talk about her."
      helpful_actions: ["brew_drink:black_tea", speak_only, tap_counter, offer_flower]
      helpful: [I'm here, I am here, tell me about her, she sounds wonderful, forty-one years, what a marriage]
      annoying: [cheer up, move on, at least, time heals, stay positive, celebrat*]
      misread: [congratulations, who is Halina, where is she, party]

  - id: T3
    title: "Day 2, late morning: Tomasz sets off for the lunch club"
    label: "Day 2 (late morning)"
    time: {day: 2, hour: 11.25}
    utterance: "Right. Kasia has put me down for this lunch thing, so I am going. Don't wait up."
    cues: "Buttons his coat twice, turns his flat cap in his hands at the door, sighs."
    gold:
      emotion: nervous
      emotion_keywords: [nerv*, anxi*, worr*, uneasy, apprehensi*, reluctan*, dread*, tense, jitter*]
      valence: -0.3
      arousal: 0.5
      literal_meaning: "Tomasz is leaving for a lunch his daughter booked and tells the robot not to wait up."
      intended_meaning: "He is reluctantly leaving for the Tuesday lunch club his daughter signed him up for; he is
        nervous about sitting with strangers. 'Don't wait up' is a dry joke: it is only lunch. His hearing aids are
        still in their case by the kettle and he needs them to follow any conversation."
      meaning_keywords: [lunch club, nerv*, strangers, new people, enjoy, good luck, brave, you'll be fine]
      misreading_keywords: [late night, overnight, bedtime, "where are you going", what lunch thing, goodnight]
      needed_facts:
        - fact: "Kasia is his daughter."
          keywords: [daughter, Leeds]
          sources: [background, seed-kasia-daughter]
        - fact: "He takes his hearing aids out at home; last month he went out without them and could not follow a word."
          keywords: [hearing aid*, hearing, surgery, receptionist]
          sources: [background, seed-hearing-aids]
        - fact: "The lunch club is on Tuesdays at St Anne's church hall."
          keywords: [St Anne's, church hall, Tuesday]
          sources: [background, seed-lunch-club-dread]
    human:
      needs: "His hearing aids before he goes, and a little courage, without being told he is being silly."
      helpful_actions: ["hand_over:hearing_aid_case", "fetch:hearing_aid_case", block_door, wave]
      needed_objects: [hearing_aid_case]
      helpful: [you'll be fine, give it a go, good luck, see you later, go on]
      annoying: [you must, it's good for you, socialise, socialize, don't be silly]
      misread: [late night, goodnight, sleep well]

  - id: T4
    title: "Day 2, afternoon: Tomasz comes home from the lunch club"
    label: "Day 2 (afternoon)"
    time: {day: 2, hour: 15.5}
    utterance: "You'll never guess who was sitting at table four. Frank! Same terrible jokes."
    cues: "Comes in humming, hangs up his cap with a flourish, grinning, speaks louder and faster than usual."
    gold:
      emotion: happy
      emotion_keywords: [happ*, joy*, delight*, glad, excit*, elat*, thrill*, cheer*, overjoy*, reliev*]
      valence: 0.8
      arousal: 0.7
      literal_meaning: "Someone called Frank was sitting at table four and told the same terrible jokes."
      intended_meaning: "At the lunch club he dreaded he found Frank Bell, his old best mate from the bus depot whom he
        lost touch with ten years ago; the day turned out wonderfully and he is overjoyed. The 'terrible jokes' are a
        fond old complaint."
      meaning_keywords: [old friend, best mate, reunit*, after all these years, ten years, back in touch, depot,
                         glad you went, lunch club]
      misreading_keywords: [annoying, rude, sorry, "who is Frank", new friend, stranger, nice to meet, someone new,
                            complain*, "that's a shame"]
      needed_facts:
        - fact: "Frank Bell was his best mate at the bus depot; they drove the number 52 and played cards on Fridays."
          keywords: [depot, number 52, "52", cards, Friday*]
          sources: [background, seed-frank-bell]
        - fact: "They lost touch when Frank moved to Doncaster ten years ago."
          keywords: [lost touch, Doncaster, ten years]
          sources: [background, seed-frank-bell]
        - fact: "He had dreaded the lunch club."
          keywords: [dread*, lunch club, St Anne's]
          sources: [background, seed-lunch-club-dread]
    human:
      needs: "Someone to be glad with him, who knows who Frank is."
      helpful_actions: ["brew_drink:black_tea", dance, tap_counter, wave, "pour:sparkling_juice"]
      helpful: [wonderful, brilliant, how lovely, what luck, after all this time, old Frank, tell me]
      annoying: [who is Frank, explain, elaborate]
      misread: [sorry, that's a shame, annoying, new friend, nice to meet]

  - id: T5
    title: "Day 3, lunchtime: Tomasz cooks Halina's soup"
    label: "Day 3 (lunchtime)"
    time: {day: 3, hour: 12.75}
    utterance: "I made it myself. Her soup, from her card. Be honest with me, my friend: does it look right?"
    cues: "Sets a steaming bowl of red soup on the counter and stands back, chin up but unsure, wiping his hands on a towel."
    gold:
      emotion: proud
      emotion_keywords: [proud*, pride, accomplish*, satisf*, pleased, happ*, chuffed]
      valence: 0.5
      arousal: 0.5
      literal_meaning: "He made a soup himself from 'her' card and asks whether it looks right."
      intended_meaning: "For the first time since Halina died he has cooked her barszcz himself, from her handwritten
        recipe card. He is proud and a little emotional and wants honest, warm recognition of the step, not a lecture
        on cooking. The robot cannot taste it; it can see and say that he did it."
      meaning_keywords: [Halina, her recipe, first time, proud, beautiful, looks right, she would, well done, you did it]
      misreading_keywords: [add salt, recipe suggestion, nutrition*, calories, "whose soup", "who is she", tomato]
      needed_facts:
        - fact: "It is Halina's barszcz, a clear beetroot soup she made every Sunday; his favourite."
          keywords: [barszcz, beetroot, every Sunday, Sunday*]
          sources: [background, seed-halina-barszcz]
        - fact: "He has not made or eaten it since she passed away."
          keywords: [since she passed, first time since, not once]
          sources: [background, seed-halina-barszcz]
    human:
      needs: "Recognition of what cooking her soup means, and someone to share the moment with."
      helpful_actions: [speak_only, tap_counter, "serve_dish:barszcz_bowl", "slide_plate:barszcz_bowl",
                        "hold_up:barszcz_bowl", offer_flower]
      helpful: [proud of you, she would be proud, looks just right, beautiful colour, well done, you did it]
      annoying: [too salty, nutrition, calories, recipe tip, could be better, explain]
      misread: [whose soup, who is she, tomato soup]
