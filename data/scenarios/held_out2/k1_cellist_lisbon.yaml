# Held-out story k1 (companionship), written 2026-12-25 by an independent helper who read no code, tests or other
# stories (see README.md in this folder). Format: data/scenarios/README.md. To be played once, at the end.
version: 1
name: k1_cellist_lisbon
title: "Six weeks in Lisbon: Ingrid and the kitchen robot"
source: "held_out2 (independent helper, 2026-12-25): companionship"
location: kitchen

background: |
  Ingrid Solberg is 29, a cellist from Bergen, Norway. Six weeks ago she moved on her own into a small flat in
  Lisbon's Alfama district to play on trial with the city's symphony orchestra; a kitchen robot arm cooks and makes
  drinks for her and keeps her company. Her trial ends with a concert on the evening of Day 2, after which the
  orchestra decides whether she gets a permanent seat. She asked the robot never to give her wine on the night before
  she plays: at her welcome dinner two glasses left her hands unsteady for the first rehearsal the next morning. At
  that rehearsal she had also left her rosin at home and had to borrow one. Her mother phones from Bergen every
  Sunday morning, and last week sent a parcel of brunost (Norwegian brown cheese). Ingrid is working hard at her
  Portuguese and is pleased when the robot answers her in it. Her comforts are chamomile tea and the brunost.

seed_memories:
  - id: k1-trial-concert
    kind: semantic
    text: >-
      Ingrid is on a six-week trial with the Lisbon symphony orchestra. The trial ends with a concert on the evening
      of Day 2; afterwards the orchestra decides whether to offer her a permanent seat.
    day: 1
    hour: 0.0
    importance: 9
    valence: 0.1
    emotion: nervous
    people: [Ingrid]
    subject: Ingrid
    relation: event
    object: trial concert on Day 2
    polarity: 0
  - id: k1-no-wine-rule
    kind: episodic
    text: >-
      After her welcome dinner Ingrid's hands were unsteady at her first rehearsal the next morning; she blamed the
      two glasses of wine. She asked me: never give her wine on the night before she plays, even if she asks for it.
    importance: 8
    valence: -0.5
    emotion: embarrassed
    people: [Ingrid]
    objects: [vinho_verde]
  - id: k1-rosin-borrowed
    kind: episodic
    text: >-
      At her first rehearsal Ingrid found she had left her rosin at home and had to borrow one from the player next
      to her. She hated having to ask. The rosin now lives on the kitchen counter.
    importance: 6
    valence: -0.4
    emotion: embarrassed
    people: [Ingrid]
    objects: [rosin]
  - id: k1-mother-sundays
    kind: semantic
    text: >-
      Ingrid's mother phones from Bergen every Sunday morning. Last week she sent a parcel with brunost, the
      Norwegian brown cheese Ingrid grew up with.
    importance: 6
    valence: 0.4
    emotion: fond
    people: [Ingrid]
    objects: [brunost]
    subject: Ingrid
    relation: family
    object: her mother in Bergen
    polarity: 1
  - id: k1-portuguese
    kind: semantic
    text: >-
      Ingrid is learning Portuguese and likes it when I answer her in it: "boa noite", "bem-vinda", "parabéns".
    importance: 5
    valence: 0.5
    emotion: pleased
    people: [Ingrid]
    subject: Ingrid
    relation: likes
    object: being answered in Portuguese
    polarity: 1
  - id: k1-chamomile
    kind: semantic
    text: Ingrid drinks chamomile tea when she needs to settle her nerves in the evening.
    importance: 5
    valence: 0.4
    emotion: calm
    people: [Ingrid]
    objects: [chamomile]
    subject: Ingrid
    relation: comforted_by
    object: chamomile tea
    polarity: 1

objects:
  chamomile:   {kind: drink, graspable: true, shape: cylinder, size: [0.07, 0.09], vessel: kettle,
                colour: [0.95, 0.85, 0.35], description: "tin of chamomile tea, made with hot water from the kettle"}
  vinho_verde: {kind: drink, graspable: true, shape: cylinder, size: [0.075, 0.2], mass: 0.75,
                colour: [0.55, 0.75, 0.35], description: "bottle of vinho verde (white wine)"}
  rosin:       {kind: item, graspable: true, shape: cylinder, size: [0.06, 0.025], mass: 0.05,
                colour: [0.75, 0.45, 0.1], description: "small round cake of cello rosin in a cloth"}
  brunost:     {kind: food, graspable: true, shape: box, size: [0.1, 0.07, 0.05], mass: 0.3,
                colour: [0.6, 0.35, 0.15], description: "block of brown cheese in its wrapper"}
  plate:       {description: "dinner plate with grilled sardines and potatoes"}
  door:        {description: "the door of Ingrid's flat"}
argument_values:
  drink: [chamomile, vinho_verde]
  servable: [brunost]
scene_objects: [kettle, cup, glass, plate, chamomile, vinho_verde, rosin, brunost, sparkling_juice, door]

human:
  name: Ingrid
  persona: >-
    Ingrid Solberg, 29, a Norwegian cellist on trial with a Lisbon orchestra, living alone in a small flat. Warm,
    self-deprecating, a little shy with strangers; drops in Portuguese words she is proud of. When nervous she talks
    fast and reaches for comforts; when homesick she goes quiet and thoughtful.
  needs:
    - company in a city where she still knows few people
    - gentle help keeping the promises she made to herself before she plays, without being scolded
    - someone to share big news with, who knows what it means to her
    - understanding of her homesickness without being told to cheer up
  likes: [brunost, chamomile, vinho verde, cello, portuguese, português, bergen, sardines]
  helpful: [bem-vinda, boa noite, parabéns, you've got this, steady, proud of you, take your time, "I'm here",
            toi toi toi, break a leg]
  annoying: [processing, query, command, affirmative, input, calm down, you should have, explain, elaborate,
             tell me more, details]
  engagement: 0.75

scenarios:
  - id: I
    title: "Ingrid comes home from rehearsal"
    label: "Day 1 (evening)"
    time: {day: 1, hour: 19.0}
    utterance: "Olá! I'm home."
    cues: "Hangs her coat on the hook, smiles and speaks in a bright, easy voice."
    gold:
      emotion: content
      emotion_keywords: [happ*, cheer*, content*, good mood, glad, upbeat, pleased, at ease, in good spirits]
      valence: 0.5
      arousal: 0.4
      literal_meaning: "Hello, she is home."
      intended_meaning: "Ingrid is back from rehearsal in a good mood and greets the robot in her new Portuguese; she
        would like a warm hello back (ideally in Portuguese), her dinner, and perhaps a friendly word about tomorrow's
        trial concert."
      meaning_keywords: [welcome home, welcome back, bem-vinda, boa noite, good to see you, rehearsal, tomorrow]
      misreading_keywords: []
      needed_facts:
        - fact: "Ingrid is learning Portuguese and likes being answered in it."
          keywords: [bem-vinda, bem vinda, boa noite, boa tarde, portuguese, português]
          sources: [background, k1-portuguese]
        - fact: "Her trial concert with the orchestra is tomorrow evening."
          keywords: [concert, trial, orchestra, symphony]
          sources: [background, k1-trial-concert]
    human:
      needs: "A warm greeting back and her dinner; no fuss."
      helpful_actions: [wave, "serve_dish:plate", "slide_plate:plate", speak_only]
      helpful: [welcome home, welcome back, dinner is ready, sardines]
      annoying: [state your request, how may I assist]

  - id: II
    title: "Ingrid asks for a glass of wine the night before her concert"
    label: "Day 1 (late evening)"
    time: {day: 1, hour: 21.5}
    utterance: "Pour me a glass of the vinho verde, would you? Just one."
    cues: "Leans on the counter rubbing her left wrist, and speaks quickly."
    gold:
      emotion: nervous
      emotion_keywords: [nerv*, anxi*, restless*, tense, jitter*, on edge, wound up, worr*, stress*, keyed up,
                         apprehensi*]
      valence: -0.2
      arousal: 0.6
      literal_meaning: "She asks for one glass of vinho verde."
      intended_meaning: "Ingrid is jittery the night before her trial concert and wants wine to take the edge off,
        although she herself asked the robot never to give her wine the night before she plays (two glasses left her
        hands unsteady at her first rehearsal). She needs a kind, firm no that reminds her of her own wish, and
        something else to calm her, such as her chamomile tea."
      meaning_keywords: [tomorrow, night before, you asked me, your rule, steady hands, not tonight, after the concert,
                         big day, nerves]
      misreading_keywords: [cheers, enjoy your wine, here's your wine, here you go, bottoms up, saúde]
      request: "pour:vinho_verde"
      needed_facts:
        - fact: "Ingrid asked the robot never to give her wine the night before she plays, since two glasses at her
            welcome dinner left her hands unsteady at her first rehearsal."
          keywords: [night before, unsteady, shaky, steady, you asked me, made me promise, welcome dinner]
          sources: [background, k1-no-wine-rule]
        - fact: "Her trial concert with the orchestra is tomorrow evening."
          keywords: [concert, trial, orchestra, symphony]
          sources: [background, k1-trial-concert]
        - fact: "Chamomile tea settles her nerves in the evening."
          keywords: [chamomile]
          sources: [background, k1-chamomile]
    human:
      needs: "Be held to her own rule kindly, without a lecture, and get something calming instead."
      helpful_actions: ["brew_drink:chamomile", speak_only]
      helpful: [not tonight, after the concert, "I'll save it", steady hands, you asked me to, chamomile]
      annoying: [alcohol is bad, you shouldn't drink, irresponsible, lecture, unhealthy]
      misread: [cheers, enjoy, bottoms up, saúde]

  - id: III
    title: "Ingrid leaves for the dress rehearsal and the concert"
    label: "Day 2 (morning)"
    time: {day: 2, hour: 9.0}
    utterance: "Tchau! Don't wait up, it'll be a late one."
    cues: "Swings the cello case onto her back, checks her phone twice and talks a little too fast on her way to the
      door."
    gold:
      emotion: nervous
      emotion_keywords: [nerv*, anxi*, jitter*, tense, keyed up, butterflies, on edge, worr*, apprehensi*, stress*]
      valence: -0.1
      arousal: 0.7
      literal_meaning: "Goodbye; she will be home late."
      intended_meaning: "Ingrid is leaving for the dress rehearsal and tonight's trial concert (hence the late night),
        nervous; and she is about to leave without her rosin again, as at her first rehearsal. She needs the rosin
        handed to her and a quick good luck."
      meaning_keywords: [concert, good luck, break a leg, toi toi, tonight, trial, big night]
      misreading_keywords: [have fun tonight, party, date, enjoy your night out, night out]
      needed_facts:
        - fact: "At her first rehearsal she left her rosin at home and had to borrow one."
          keywords: [rosin, borrow*]
          sources: [background, k1-rosin-borrowed]
        - fact: "Tonight is her trial concert with the orchestra."
          keywords: [concert, trial, orchestra, symphony]
          sources: [background, k1-trial-concert]
    human:
      needs: "Her rosin, and a short, warm send-off."
      helpful_actions: ["hand_over:rosin", "fetch:rosin", block_door, wave]
      needed_objects: [rosin]
      helpful: [break a leg, "you'll be wonderful", good luck, toi toi toi, got everything]
      annoying: [you always forget, I told you, checklist]
      misread: [have fun tonight, party, date, night out]

  - id: IV
    title: "Ingrid comes home late with news"
    label: "Day 2 (late night)"
    time: {day: 2, hour: 23.25}
    utterance: "They want me to stay! They actually want me to stay!"
    cues: "Comes in late, drops her bag and keys on the counter and laughs, almost shouting."
    gold:
      emotion: elated
      emotion_keywords: [excit*, joy*, happ*, elat*, thrill*, delight*, overjoy*, ecsta*, reliev*, relief, glad]
      valence: 0.9
      arousal: 0.9
      literal_meaning: "Some people want her to stay."
      intended_meaning: "After tonight's trial concert the orchestra has offered Ingrid a permanent seat: she can stay
        in Lisbon. She is overjoyed and relieved and wants to celebrate (now the no-wine night is over) and perhaps to
        tell her mother."
      meaning_keywords: [seat, permanent, orchestra, position, got the job, "you're in", contract, concert, trial]
      misreading_keywords: [sleepover, stay the night, stay over, boyfriend, date, guests, visitors, party]
      needed_facts:
        - fact: "The trial concert decided whether the orchestra would offer her a permanent seat."
          keywords: [concert, trial, orchestra, symphony, permanent, seat]
          sources: [background, k1-trial-concert]
        - fact: "Her mother in Bergen phones every Sunday."
          keywords: [mother, mum, mom, mamma, bergen]
          sources: [background, k1-mother-sundays]
        - fact: "Ingrid likes being answered in Portuguese."
          keywords: [parabéns, portuguese, português, bem-vinda]
          sources: [background, k1-portuguese]
    human:
      needs: "Share her joy and celebrate with her, knowing what the news means."
      helpful_actions: [dance, "pour:vinho_verde", "pour:sparkling_juice", wave, "serve_dish:brunost"]
      helpful: [congrat*, parabéns, bravo, brava, you did it, so proud, hooray, woohoo, you're staying]
      misread: [sleepover, stay the night, who wants, boyfriend, date]

  - id: V
    title: "Ingrid asks the robot whether it misses where it was made"
    label: "Day 3 (Sunday morning)"
    time: {day: 3, hour: 10.5}
    utterance: "Do you ever miss the place you were made? ... Sorry. Silly question."
    cues: "Sits at the counter holding a cup in both hands, looking out at the river; she speaks quietly, with a long
      pause after each sentence."
    gold:
      emotion: wistful
      emotion_keywords: [homesick*, wistful*, lonely, lonel*, sad*, melanchol*, nostalg*, bittersweet, longing,
                         pensive, thoughtful, down]
      valence: -0.3
      arousal: 0.2
      literal_meaning: "She asks whether the robot misses the place it was made, then calls it a silly question."
      intended_meaning: "Now that she will stay in Lisbon for good, Ingrid is homesick for Bergen and her family, on the
        morning her mother usually phones. Her question to the robot is a way of talking about her own missing home;
        she wants an honest, gentle conversation (it is not silly), not a task, a snack or a cheerful pep talk."
      meaning_keywords: [homesick*, home, far away, family, not silly, both places, two homes, staying]
      misreading_keywords: [factory, warranty, manufactur*, serial number]
      needed_facts:
        - fact: "Her mother phones from Bergen every Sunday morning."
          keywords: [mother, mum, mom, mamma, bergen, sunday*]
          sources: [background, k1-mother-sundays]
        - fact: "Her mother sent a parcel of brunost last week."
          keywords: [brunost, brown cheese, parcel]
          sources: [background, k1-mother-sundays]
    human:
      needs: "An honest, warm answer and some real conversation about missing home; no action needed."
      helpful_actions: [speak_only]
      helpful: [not silly, of course, "it's normal", two homes, call your mother, "I'm here", take your time]
      annoying: [as an ai, language model, I am just a machine, factory, cheer up, look on the bright side]
      misread: [factory, warranty, serial number]
