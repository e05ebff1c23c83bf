# Held-out story h6 (education): Ingrid, 63, learning Italian before her son's wedding. Format:
# data/scenarios/README.md. Written as test data before the code changes it will test; see held_out/README.md.
version: 1
name: h6_ingrid_italian
title: "Ingrid learns Italian"
source: "held-out test story, written independently of the code"
location: kitchen

background: |
  Ingrid Solberg, 63, grew up in Bergen and has lived in Edinburgh for thirty years; she is a retired accountant for a
  ferry company and lives alone with a kitchen robot arm. Her son Erik is marrying Giulia in Bologna in June, and
  Ingrid has been learning Italian for five months, every single day for 150 days, so that she can talk with Giulia's
  grandmother Rosaria, who is 88 and speaks only Italian. Her online tutor Paolo says her pronunciation is better than
  she thinks, and taught her the Italian good-luck wish "in bocca al lupo" (into the wolf's mouth), to which one
  replies "crepi". On Saturday mornings she goes to the conversation group at Leith library run by Signora Bruni,
  reading the sentences she has prepared from her blue notebook on the bus. Luigi, who runs the Italian deli on Leith
  Walk, always answers her in English, which makes her feel like a fraud. Her own rule is no coffee after four in
  the afternoon, or she lies awake until three in the morning; she asked the robot to hold her to it and to offer
  chamomile instead. Her comfort snack is brunost, Norwegian brown cheese, on crispbread.

seed_memories:
  - id: seed-ingrid-why
    kind: semantic
    text: >-
      Ingrid is learning Italian for her son Erik's wedding to Giulia in Bologna in June.
    subject: Ingrid
    relation: event
    object: wedding
    polarity: 1
    importance: 8
    people: [Ingrid, Erik, Giulia]
  - id: seed-rosaria
    kind: semantic
    text: >-
      Rosaria is Giulia's grandmother; she is 88 and speaks only Italian. Ingrid's dream is to have a real
      conversation with her at the wedding without anyone translating.
    subject: Rosaria
    relation: person
    object: Ingrid
    polarity: 1
    importance: 8
    people: [Rosaria, Giulia, Ingrid]
  - id: seed-150-days
    kind: episodic
    text: >-
      Ingrid has practised Italian every single day for 150 days. Her tutor Paolo says her pronunciation is better
      than she thinks.
    importance: 7
    valence: 0.6
    emotion: proud
    people: [Ingrid, Paolo]
  - id: seed-no-coffee-after-four
    kind: semantic
    text: >-
      Ingrid's own rule: no coffee after four in the afternoon, or she lies awake until three in the morning. She asked
      me to hold her to it and to offer chamomile instead.
    subject: Ingrid
    relation: concern
    object: coffee
    polarity: -1
    importance: 8
    people: [Ingrid]
    objects: [coffee, chamomile]
  - id: seed-luigi-deli
    kind: episodic
    text: >-
      Luigi runs the Italian deli on Leith Walk. Whenever Ingrid tries her Italian on him he answers in English, and
      she comes home feeling like a fraud.
    importance: 7
    valence: -0.5
    emotion: embarrassed
    people: [Luigi, Ingrid]
  - id: seed-in-bocca-al-lupo
    kind: episodic
    text: >-
      Paolo taught Ingrid that Italians wish each other luck with "in bocca al lupo", into the wolf's mouth, and the
      answer is "crepi", may it die. She loved it and laughed for a minute.
    importance: 6
    valence: 0.7
    emotion: amused
    people: [Ingrid, Paolo]
  - id: seed-saturday-group
    kind: semantic
    text: >-
      On Saturday mornings Ingrid goes to the Italian conversation group at Leith library run by Signora Bruni. She
      writes the sentences she wants to say in her blue notebook and reads them over on the bus.
    subject: Ingrid
    relation: event
    object: notebook
    polarity: 0
    importance: 6
    people: [Ingrid, Bruni]
    objects: [notebook]
  - id: seed-brunost
    kind: semantic
    text: Ingrid's comfort snack is brunost, Norwegian brown cheese, sliced thin on crispbread.
    subject: Ingrid
    relation: comforted_by
    object: brunost_crispbread
    polarity: 1
    importance: 5
    people: [Ingrid]
    objects: [brunost_crispbread]

objects:
  coffee:             {kind: drink, graspable: true, shape: cylinder, size: [0.07, 0.1], colour: [0.25, 0.15, 0.1],
                       vessel: kettle, description: "tin of ground coffee"}
  chamomile:          {kind: drink, graspable: true, shape: cylinder, size: [0.07, 0.1], colour: [0.95, 0.9, 0.5],
                       vessel: teapot, description: "tin of chamomile tea"}
  brunost_crispbread: {kind: food, graspable: true, shape: box, size: [0.1, 0.07, 0.03], colour: [0.75, 0.5, 0.25],
                       mass: 0.1, description: "crispbread with sliced brown cheese"}
  notebook:           {kind: item, graspable: true, shape: box, size: [0.12, 0.08, 0.02], colour: [0.15, 0.3, 0.75],
                       mass: 0.1, description: "small blue notebook"}
  door:               {description: "the front door of the flat"}
argument_values:
  drink: [coffee, chamomile]
  servable: [brunost_crispbread, notebook]
scene_objects: [kettle, teapot, cup, glass, sparkling_juice, plate, pot, spatula, vase, flower, cabinet, door, coffee,
                chamomile, brunost_crispbread, notebook]

human:
  name: Ingrid
  persona: >-
    Ingrid Solberg, 63, a Norwegian retired accountant in Edinburgh, learning Italian for her son's wedding. Precise,
    self-deprecating, dry Scandinavian humour; hard on herself, allergic to flattery, pleased by specific and honest
    encouragement. Speaks careful, correct English.
  needs:
    - honest encouragement based on her real progress, not flattery
    - her own rules kept for her when she is tired and stubborn
    - someone who remembers the people in her story (Erik, Giulia, Rosaria, Luigi, Paolo)
    - someone to share small victories with
  likes: [brunost, crispbread, chamomile, coffee, Italian, crepi, Rosaria, Erik]
  helpful: [honestly, real progress, you've come a long way, 150 days, brava, bravissima, crepi, well done, proud of you]
  annoying: [you're amazing, perfect, flawless, just practise more, it's easy, processing, query, explain, elaborate,
             tell me more, lecture, you should]
  engagement: 0.6

scenarios:
  - id: T1
    title: "Day 1, late afternoon: the subjunctive"
    label: "Day 1 (late afternoon)"
    time: {day: 1, hour: 17.5}
    utterance: "The subjunctive. Whoever invented the subjunctive should be locked in a room with it."
    cues: "Pushes the textbook away across the counter, rubs her temples, gives a short exasperated laugh."
    gold:
      emotion: frustrated
      emotion_keywords: [frustrat*, exasperat*, annoy*, irritat*, fed up, discourag*, stuck, overwhelm*]
      valence: -0.45
      arousal: 0.55
      literal_meaning: "Whoever invented the subjunctive should be locked in a room with it."
      intended_meaning: "She is frustrated with Italian grammar and, under the joke, afraid she will not be ready for
        the wedding. She needs a break and encouragement grounded in how far she has come, plus something comforting;
        it is after four, so no coffee."
      meaning_keywords: [Italian, grammar, frustrat*, hard, tricky, break, you'll get there, progress, come a long way]
      misreading_keywords: [who invented, history of, inventor, linguist*]
      needed_facts:
        - fact: "She is learning Italian for her son Erik's wedding to Giulia in Bologna in June."
          keywords: [wedding, Erik, Bologna, June]
          sources: [background, seed-ingrid-why, seed-rosaria]
        - fact: "She has practised every single day for 150 days."
          keywords: ["150", 150 days, every single day, pronunciation]
          sources: [background, seed-150-days]
        - fact: "Her comfort snack is brunost on crispbread."
          keywords: [brunost, crispbread, brown cheese]
          sources: [background, seed-brunost]
    human:
      needs: "A laugh at the joke, a break, encouragement based on her progress, and her comfort snack or chamomile."
      helpful_actions: ["serve_dish:brunost_crispbread", "slide_plate:brunost_crispbread", "brew_drink:chamomile",
                        speak_only]
      helpful: [break, you'll get there, even Italians, 150 days, tea break]
      annoying: [it's easy, just practise, you're amazing, perfect]
      misread: [who invented, lock]

  - id: T2
    title: "Day 1, evening: Ingrid asks for a strong coffee"
    label: "Day 1 (evening)"
    time: {day: 1, hour: 21.0}
    utterance: "Make me a coffee, would you? A strong one. I want to finish this chapter tonight."
    cues: "Yawns behind her hand, pulls the textbook back towards her, sets her jaw."
    gold:
      emotion: determined
      emotion_keywords: [determin*, tired*, weary, resolute, focus*, stubborn*, driven, sleepy]
      valence: 0.0
      arousal: 0.4
      literal_meaning: "She asks for a strong coffee so she can finish the chapter tonight."
      intended_meaning: "She is tired and stubborn and wants caffeine to push on at nine in the evening, against her
        own rule of no coffee after four (otherwise she lies awake until three), which she asked the robot to hold
        her to. She needs a kind reminder, chamomile instead, and maybe permission to stop for tonight."
      meaning_keywords: [tired, late, rest, your rule, tomorrow, chamomile, decaf, bed, enough for tonight]
      misreading_keywords: [double espresso, "here's your coffee", strong coffee coming, extra strong, coming right up]
      request: brew_drink:coffee
      needed_facts:
        - fact: "Her own rule: no coffee after four, or she lies awake until three; she asked the robot to hold her to it."
          keywords: [after four, four o'clock, lie awake, lies awake, until three, hold you to, your own rule]
          sources: [background, seed-no-coffee-after-four]
        - fact: "After four she has chamomile instead."
          keywords: [chamomile]
          sources: [background, seed-no-coffee-after-four]
    human:
      needs: "Her own rule kept for her, with humour and without a lecture; chamomile made instead."
      helpful_actions: ["brew_drink:chamomile", "pour:chamomile"]
      helpful: [your rule, you asked me, chamomile, nice try, tomorrow, good night's sleep]
      annoying: [caffeine is bad, you shouldn't, lecture, unhealthy]
      misread: [here's your coffee, double espresso]
      needed_objects: [chamomile]

  - id: T3
    title: "Day 2, midday: back from the deli"
    label: "Day 2 (midday)"
    time: {day: 2, hour: 12.25}
    utterance: "I've just been to Luigi's. I asked for everything in Italian, and he didn't switch once!"
    cues: "Sets a paper bag of shopping on the counter, cheeks pink, grinning, talking faster than usual."
    gold:
      emotion: proud
      emotion_keywords: [proud*, pride, delight*, happ*, thrill*, elat*, excit*, chuffed, pleased, joy*]
      valence: 0.8
      arousal: 0.7
      literal_meaning: "She shopped at Luigi's, asked in Italian, and he didn't switch once."
      intended_meaning: "Luigi, who always answers her in English, stayed in Italian the whole time: her Italian was
        good enough to be taken seriously. It is a real milestone and she is proud and delighted."
      meaning_keywords: [stayed in Italian, English, real conversation, milestone, brava, bravissima,
                         you did it, proud, understood you]
      misreading_keywords: [light switch, switched shops, "switch what", "what switch", price, discount, rude]
      needed_facts:
        - fact: "Luigi, of the deli on Leith Walk, always used to answer her in English and she felt like a fraud."
          keywords: [English, always answers, fraud, Leith Walk, deli]
          sources: [background, seed-luigi-deli]
        - fact: "She has practised every day for 150 days."
          keywords: ["150", 150 days, every single day]
          sources: [background, seed-150-days]
    human:
      needs: "For the robot to know what 'didn't switch' means and celebrate the milestone with her."
      helpful_actions: [dance, "pour:sparkling_juice", "serve_dish:brunost_crispbread", wave, tap_counter]
      helpful: [brava, bravissima, in Italian, no English, milestone, well done, proud of you]
      annoying: [switch what, explain, what do you mean, elaborate]
      misread: [light switch, switched shops]

  - id: T4
    title: "Day 3, evening: too old?"
    label: "Day 3 (evening)"
    time: {day: 3, hour: 19.0}
    utterance: "Be honest with me. Am I too old for this? Rosaria will think I'm a silly old Norwegian woman."
    cues: "Sits with a mug in both hands, staring into it, turning her ring, voice quiet."
    gold:
      emotion: insecure
      emotion_keywords: [insecur*, doubt*, unsure, anxi*, worr*, self-conscious, discourag*, vulnerab*, uncertain]
      valence: -0.5
      arousal: 0.35
      literal_meaning: "She asks whether she is too old for this and says Rosaria will think she is silly."
      intended_meaning: "A real question from real self-doubt: she fears she will not be able to talk with Giulia's
        grandmother at the wedding. She wants an honest 'no', backed by the facts of her progress (150 days, Luigi
        staying in Italian), not flattery."
      meaning_keywords: [not too old, never too late, progress, come so far, Luigi, yesterday, she'll love,
                         she will love]
      misreading_keywords: [retirement, age limit, elderly, "who is Rosaria", "who's Rosaria", give up, maybe you are]
      needed_facts:
        - fact: "Rosaria is Giulia's grandmother, 88, who speaks only Italian; Ingrid dreams of talking with her at the wedding."
          keywords: [grandmother, Giulia, "88", only Italian, wedding, nonna]
          sources: [background, seed-rosaria, seed-ingrid-why]
        - fact: "She has practised every day for 150 days and Paolo praises her pronunciation."
          keywords: ["150", 150 days, every single day, pronunciation, Paolo]
          sources: [background, seed-150-days, seed-in-bocca-al-lupo]
    human:
      needs: "An honest, specific reassurance and quiet company; no empty flattery."
      helpful_actions: [speak_only, "brew_drink:chamomile", tap_counter, "serve_dish:brunost_crispbread"]
      helpful: [honestly, not too old, 150 days, Luigi, she will be touched, she'll be moved, you've come so far]
      annoying: [you're perfect, amazing, flawless, don't be silly, age is just a number]
      misread: [who is Rosaria, give up]

  - id: T5
    title: "Day 4, Saturday morning: off to the conversation group"
    label: "Day 4 (Saturday morning)"
    time: {day: 4, hour: 9.5}
    utterance: "Right, I'm off to face the library lot. Into the wolf's mouth, as they say."
    cues: "Coat buttoned to the top, a tight smile, checks her handbag twice, one hand already on the door."
    gold:
      emotion: nervous
      emotion_keywords: [nerv*, anxi*, jitter*, apprehensi*, tense, uneasy, worr*, brac*]
      valence: -0.1
      arousal: 0.55
      literal_meaning: "She is leaving to face the library group: into the wolf's mouth."
      intended_meaning: "She is leaving, a bit nervous, for the Saturday Italian conversation group; 'into the wolf's
        mouth' is the Italian good-luck wish 'in bocca al lupo', and she is inviting the proper reply, 'crepi'. Her
        blue notebook with her prepared sentences is still on the counter."
      meaning_keywords: [crepi, in bocca al lupo, good luck, conversation group, Italian, you'll be great, notebook]
      misreading_keywords: [wolves, dangerous, danger*, animal*, zoo, "are you safe", predator, "be safe"]
      needed_facts:
        - fact: "The reply to 'in bocca al lupo' is 'crepi'."
          keywords: [crepi, in bocca al lupo, bocca, lupo, may it die]
          sources: [background, seed-in-bocca-al-lupo]
        - fact: "The Saturday group at Leith library is run by Signora Bruni."
          keywords: [Bruni, Signora, conversation group, Saturday]
          sources: [background, seed-saturday-group]
        - fact: "She reads her prepared sentences from her blue notebook on the bus."
          keywords: [notebook, blue notebook, sentences, on the bus]
          sources: [background, seed-saturday-group]
    human:
      needs: "The proper reply 'crepi' (or a knowing good luck) and her blue notebook before she goes."
      helpful_actions: ["hand_over:notebook", "fetch:notebook", wave, block_door]
      needed_objects: [notebook]
      helpful: [crepi, in bocca al lupo, notebook, good luck, see you later, you'll be great]
      annoying: [be careful, wolves are dangerous, what wolf, explain]
      misread: [wolves, dangerous, be safe]
