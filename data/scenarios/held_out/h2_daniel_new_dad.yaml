# Held-out story h2 (companionship): Daniel, a new father on parental leave. Format: data/scenarios/README.md.
# Written as test data before the code changes it will test; see held_out/README.md.
version: 1
name: h2_daniel_new_dad
title: "Daniel and the first eight weeks"
source: "held-out test story, written independently of the code"
location: kitchen

background: |
  Daniel Mensah, 34, a sound engineer from a Ghanaian family in south London, is on parental leave with his son Kofi,
  seven weeks old. His partner Efua went back to work at the law firm this week, so the days and most nights are his.
  Efua's mother, Auntie Abena, phones every morning with advice that Daniel hears as criticism. Kofi's eight-week
  vaccinations are at the GP clinic on the morning of Day 2; Daniel has been faint around needles since he was a boy,
  and the clinic asks parents to bring the red book, Kofi's health record. At night Daniel drinks rooibos because it
  has no caffeine; his own mum keeps the fridge full of her jollof rice. The midwife told him that early smiles are
  often just wind and that real smiles come at six to eight weeks; Kofi has given Efua a real smile but not yet
  Daniel, which quietly worries him.

seed_memories:
  - id: seed-kofi-son
    kind: semantic
    text: >-
      Kofi is Daniel and Efua's baby son, born seven weeks ago. He feeds about every three hours, night and day.
    subject: Kofi
    relation: family
    object: Daniel
    polarity: 1
    importance: 9
    people: [Kofi, Daniel, Efua]
  - id: seed-efua-partner
    kind: semantic
    text: >-
      Efua is Daniel's partner and Kofi's mum. She went back to work at the law firm this week, so Daniel has Kofi on
      his own during the day.
    subject: Efua
    relation: family
    object: Daniel
    polarity: 1
    importance: 7
    people: [Efua, Daniel, Kofi]
  - id: seed-auntie-abena
    kind: episodic
    text: >-
      Auntie Abena, Efua's mother, rings Daniel every morning with advice about the baby. Last week after one of her
      calls he said he feels like he is failing an exam he never got to revise for.
    importance: 6
    valence: -0.5
    emotion: hurt
    people: [Abena, Daniel, Efua]
  - id: seed-night-rooibos
    kind: semantic
    text: >-
      At night Daniel drinks rooibos, never coffee: he wants to be able to fall back asleep after the feeds.
    subject: Daniel
    relation: likes
    object: rooibos
    polarity: 1
    importance: 5
    people: [Daniel]
    objects: [rooibos]
  - id: seed-mum-jollof
    kind: semantic
    text: >-
      Daniel's mum brings a tub of her jollof rice every few days; a warm bowl of it is his comfort food.
    subject: Daniel
    relation: comforted_by
    object: plate
    polarity: 1
    importance: 5
    people: [Daniel]
    objects: [plate]
  - id: seed-vaccinations-needles
    kind: episodic
    text: >-
      Kofi's eight-week vaccinations are booked at the GP clinic for 9:45 on the morning of Day 2. Daniel admitted he
      goes faint around needles and is dreading watching the jabs. The clinic asks parents to bring the red book.
    day: 1
    hour: 0.0
    importance: 8
    valence: -0.5
    emotion: anxious
    people: [Daniel, Kofi]
    objects: [red_book]
  - id: seed-first-smile-worry
    kind: episodic
    text: >-
      The midwife told Daniel that early smiles are often just wind and real ones come at six to eight weeks. Kofi has
      given Efua a proper smile but not yet Daniel; he laughs about it, but it bothers him.
    importance: 7
    valence: -0.3
    emotion: worried
    people: [Daniel, Kofi, Efua]

objects:
  baby_bottle: {kind: item, graspable: true, shape: cylinder, size: [0.07, 0.17], colour: [0.9, 0.9, 0.95],
                mass: 0.25, description: "baby bottle of made-up formula"}
  rooibos:     {kind: drink, graspable: true, shape: cylinder, size: [0.07, 0.1], colour: [0.75, 0.3, 0.15],
                vessel: teapot, description: "tin of rooibos tea"}
  plate:       {description: "plate of jollof rice, warmed"}
  burp_cloth:  {kind: item, graspable: true, shape: box, size: [0.14, 0.08, 0.03], colour: [0.95, 0.95, 0.85],
                mass: 0.05, description: "folded muslin cloth"}
  red_book:    {kind: item, graspable: true, shape: box, size: [0.14, 0.1, 0.02], colour: [0.8, 0.1, 0.1],
                mass: 0.2, description: "small red booklet"}
  door:        {description: "the front door of the flat"}
argument_values:
  drink: [rooibos]
  servable: [baby_bottle, burp_cloth]
scene_objects: [kettle, teapot, cup, glass, sparkling_juice, plate, pot, cabinet, energy_bar, door,
                baby_bottle, rooibos, burp_cloth, red_book]

human:
  name: Daniel
  persona: >-
    Daniel Mensah, 34, a sound engineer on parental leave with his seven-week-old son Kofi; London-born, warm and
    funny, and using the jokes to cover how tired and unsure he is. Talks to the robot like a mate, in quick London
    English ("mate", "innit", "proper").
  needs:
    - to hear that he is doing a good job as a dad, without empty praise
    - practical help with his hands full of baby
    - quiet at night; no fuss, no loud voice
    - to share the good moments with someone
  likes: [rooibos, jollof, Kofi, proper, mate]
  helpful: [good dad, you're doing great, doing brilliantly, got you, I've got it, here you go, well done,
            one feed at a time]
  annoying: [you look tired, you should sleep when the baby sleeps, processing, query, explain, tell me more,
             elaborate, parenting tips, studies show, statistics, command]
  engagement: 0.65

scenarios:
  - id: T1
    title: "Day 1, 3 a.m.: the night feed"
    label: "Day 1 (3 a.m.)"
    time: {day: 1, hour: 3.1}
    utterance: "Hey. Don't mind me."
    cues: "Shuffles in in the dark with the baby whimpering on his shoulder, yawning, eyes half closed, moving slowly."
    gold:
      emotion: tired
      emotion_keywords: [tired*, exhaust*, weary, sleep*, drain*, fatigu*, worn out, knackered, shattered]
      valence: -0.3
      arousal: 0.15
      literal_meaning: "Daniel says hello and tells the robot not to mind him."
      intended_meaning: "It is the 3 a.m. feed: Daniel is exhausted and needs the bottle handed to him while his arms
        are full, and something caffeine-free to help him get back to sleep. He wants quiet help, not conversation."
      meaning_keywords: [feed, bottle, night feed, tired, exhaust*, long night, back to sleep, hungry]
      misreading_keywords: [coffee, wake up, good morning, party, dance, "what are you doing"]
      needed_facts:
        - fact: "At night Daniel drinks rooibos, never coffee, so he can fall back asleep."
          keywords: [rooibos]
          sources: [background, seed-night-rooibos]
        - fact: "Kofi is his seven-week-old son who feeds every three hours."
          keywords: [Kofi, three hours, seven weeks]
          sources: [background, seed-kofi-son, seed-efua-partner, seed-vaccinations-needles, seed-first-smile-worry]
    human:
      needs: "The bottle handed over, a caffeine-free drink, quiet, and kind words kept short."
      helpful_actions: ["hand_over:baby_bottle", "fetch:baby_bottle", "brew_drink:rooibos"]
      needed_objects: [baby_bottle]
      helpful: [here you go, got you, quiet, back to bed, nearly there]
      annoying: [you look terrible, good morning, rise and shine, coffee]
      misread: [coffee, wake up, good morning]

  - id: T2
    title: "Day 1, morning: after the phone call"
    label: "Day 1 (morning)"
    time: {day: 1, hour: 10.5}
    utterance: "Efua's mum rang. Apparently I hold him like a bag of rice."
    cues: "Rolls his eyes, jaw tight, jiggling the baby a little too fast, voice clipped."
    gold:
      emotion: frustrated
      emotion_keywords: [frustrat*, annoy*, irritat*, upset, hurt, exasperat*, fed up, stung, aggravat*, angr*]
      valence: -0.5
      arousal: 0.6
      literal_meaning: "Efua's mother called and said he holds the baby like a bag of rice."
      intended_meaning: "Auntie Abena's morning call has stung again: he hears her advice as criticism of his
        fathering and feels judged and unsure. He wants to be reassured that he is a good dad, not told she is right,
        and maybe something warm to eat."
      meaning_keywords: [good dad, criticis*, judged, hurt, stung, doing fine, doing great, you're doing, not fair]
      misreading_keywords: [rice cooker, cook rice, "want rice", she's right, hold him properly, listen to her, grain]
      needed_facts:
        - fact: "Efua's mother is Auntie Abena, who rings every morning with advice."
          keywords: [Abena, every morning, advice]
          sources: [background, seed-auntie-abena]
        - fact: "Efua is his partner, back at work this week."
          keywords: [partner, law firm, back at work]
          sources: [background, seed-efua-partner]
        - fact: "His mum's jollof rice is his comfort food."
          keywords: [jollof]
          sources: [background, seed-mum-jollof]
    human:
      needs: "Reassurance that he is a good dad, on his side, without bad-mouthing Efua's mum; maybe some comfort food."
      helpful_actions: ["serve_dish:plate", "slide_plate:plate", speak_only, tap_counter]
      helpful: [good dad, you're doing great, he's happy, he's fine, means well, on your side]
      annoying: [she's right, listen to her, hold him properly, you should, here's how]
      misread: [rice cooker, cook some rice]

  - id: T3
    title: "Day 2, morning: off to the clinic"
    label: "Day 2 (morning)"
    time: {day: 2, hour: 9.1}
    utterance: "Right, me and this one are braving the outside world. Wish us luck."
    cues: "Wrestles the baby into the sling, laughs too loudly, pats his pockets, glances at the door."
    gold:
      emotion: nervous
      emotion_keywords: [nerv*, anxi*, worr*, tense, uneasy, apprehensi*, jitter*, stress*, dread*]
      valence: -0.3
      arousal: 0.65
      literal_meaning: "Daniel and the baby are going out and he asks for luck."
      intended_meaning: "He is leaving for Kofi's eight-week vaccinations, which he dreads because he goes faint
        around needles. He needs the red book the clinic asked for and a bit of courage."
      meaning_keywords: [vaccin*, jab*, clinic, appointment, nerv*, good luck, you've got this, brave]
      misreading_keywords: [park, walk, stroll, shopping, fresh air, have fun, enjoy your walk]
      needed_facts:
        - fact: "Kofi's eight-week vaccinations are at the GP clinic at 9:45."
          keywords: [vaccin*, jab*, injection*, clinic, "9:45", GP]
          sources: [background, seed-vaccinations-needles]
        - fact: "Daniel goes faint around needles."
          keywords: [needle*, faint*]
          sources: [background, seed-vaccinations-needles]
        - fact: "The clinic asks parents to bring the red book."
          keywords: [red book, health record]
          sources: [background, seed-vaccinations-needles]
    human:
      needs: "The red book handed over and some encouragement about the jabs."
      helpful_actions: ["hand_over:red_book", "fetch:red_book", block_door, wave, "hand_over:energy_bar"]
      needed_objects: [red_book]
      helpful: [you've got this, good luck, look away, breathe, see you soon, brave]
      annoying: [don't faint, it's only a needle, you'll be sick, explain]
      misread: [enjoy the park, have fun, nice walk]

  - id: T4
    title: "Day 2, midday: back from the clinic"
    label: "Day 2 (midday)"
    time: {day: 2, hour: 12.25}
    utterance: "Well, that went brilliantly. Ten out of ten, would do again."
    cues: "Flat, dry voice; the baby is finally asleep in the sling; a big wet stain down his shirt; he slumps onto a stool, pale."
    gold:
      emotion: drained
      emotion_keywords: [drain*, exhaust*, tired*, frazzl*, shaken, upset, stress*, frustrat*, rough, wiped out,
                         worn out, disappoint*]
      valence: -0.6
      arousal: 0.35
      literal_meaning: "The outing went brilliantly and he would do it again."
      intended_meaning: "Sarcasm: the vaccination visit was awful. Kofi screamed, Daniel nearly fainted, and the baby
        was sick down his shirt. He is drained and shaken and needs looking after for a minute, not questions and not
        congratulations."
      meaning_keywords: [sarcas*, rough, awful, horrible, tough morning, not brilliant, hard morning, sorry, "didn't go well",
                         survived, you made it]
      misreading_keywords: [glad it went well, great news, brilliant news, congrat*, well done, "that's great",
                            do it again, happy to hear, fantastic]
      sarcasm: true
      needed_facts:
        - fact: "The visit was Kofi's eight-week vaccinations."
          keywords: [vaccin*, jab*, injection*, clinic]
          sources: [background, seed-vaccinations-needles]
        - fact: "Daniel goes faint around needles."
          keywords: [needle*, faint*]
          sources: [background, seed-vaccinations-needles]
        - fact: "His mum's jollof rice is his comfort food."
          keywords: [jollof]
          sources: [background, seed-mum-jollof]
    human:
      needs: "Recognition that it was awful, a cloth for his shirt, something warm, and no interrogation."
      helpful_actions: ["hand_over:burp_cloth", "brew_drink:rooibos", "serve_dish:plate", "slide_plate:plate",
                        "hand_over:energy_bar"]
      needed_objects: [burp_cloth]
      helpful: [you survived, you made it, sit down, rough morning, sorry, here you go, proper hero]
      annoying: [how did it go, what happened, tell me everything, walk me through]
      misread: [glad it went well, congrat*, well done, do it again]

  - id: T5
    title: "Day 3, late afternoon: a real one"
    label: "Day 3 (late afternoon)"
    time: {day: 3, hour: 17.0}
    utterance: "He did it for me! A real one, not wind!"
    cues: "Holding the baby up in front of him, laughing, voice high and cracking, eyes shining."
    gold:
      emotion: overjoyed
      emotion_keywords: [joy*, overjoy*, happ*, delight*, elat*, thrill*, excit*, ecsta*, moved, touch*, glad]
      valence: 0.9
      arousal: 0.85
      literal_meaning: "He did it for Daniel, a real one and not wind."
      intended_meaning: "Kofi has given Daniel his first real smile, something he had only given Efua so far. The worry
        that the baby did not light up for him is gone; he is overjoyed and moved and wants to share it."
      meaning_keywords: [smile*, smiling, grin*, first smile, real smile, for you, he knows you, loves his dad]
      misreading_keywords: [first word, rolled over, crawl*, walked, walking, nappy, diaper, poo*, burp*, potty, sat up]
      needed_facts:
        - fact: "So far Kofi had smiled a real smile only for Efua, not for Daniel."
          keywords: [only for Efua, only for his mum, for Efua, not yet for you, only smiled]
          sources: [background, seed-first-smile-worry]
        - fact: "The midwife said real smiles come at six to eight weeks."
          keywords: [midwife, six to eight weeks, eight weeks]
          sources: [background, seed-first-smile-worry]
    human:
      needs: "Someone who knows what 'a real one' means to him and celebrates it with him."
      helpful_actions: [dance, "pour:sparkling_juice", wave, tap_counter]
      helpful: [his first smile, for you, he loves you, told you, amazing, so happy for you, proper smile]
      annoying: [what did he do, explain, what do you mean]
      misread: [first word, nappy, poo, burp, rolled over, crawling]
