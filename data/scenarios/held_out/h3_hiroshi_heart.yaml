# Held-out story h3 (assistive care): Hiroshi, living alone with heart failure. Format: data/scenarios/README.md.
# Written as test data before the code changes it will test; see held_out/README.md.
version: 1
name: h3_hiroshi_heart
title: "Hiroshi and the number"
source: "held-out test story, written independently of the code"
location: kitchen

background: |
  Hiroshi Tanaka, 79, a retired piano tuner, came to Toronto from Sendai fifty years ago and lives alone in a
  seventh-floor apartment with a kitchen robot arm. He has heart failure. His cardiologist, Dr. Amsel, keeps him on a
  strict low-salt diet and a daily fluid limit, with pills at eight in the morning and eight at night from a weekly
  pill organiser. Last New Year, after a weekend of salty holiday food, his ankles swelled and he spent four nights on
  the cardiac ward. His favourite drink is genmaicha, roasted brown-rice green tea; he loves proper miso soup, which
  is far too salty for him, so the robot makes a low-salt version with half the paste, ginger and spring onion. His
  son Kenji lives in Calgary and always phones on Sunday evenings at seven; Day 1 is a Sunday and Kenji does not call.
  On Day 2 he has an echocardiogram with Dr. Amsel. The heart's pumping score (ejection fraction) was 30 percent at
  the last check; Dr. Amsel said that at 40 he would be allowed to fly to Calgary for his granddaughter Yui's
  graduation in June. Last time he forgot his referral letter and reception made him wait an hour.

seed_memories:
  - id: seed-hiroshi-pills
    kind: semantic
    text: >-
      Hiroshi takes his tablets at eight in the morning and eight at night, with food, from the weekly organiser on
      the counter. He sometimes forgets the morning ones when he is chatting.
    subject: Hiroshi
    relation: fact
    object: pill_organiser
    polarity: 0
    importance: 9
    people: [Hiroshi]
    objects: [pill_organiser]
  - id: seed-dr-amsel-low-salt
    kind: semantic
    text: >-
      Dr. Amsel, Hiroshi's cardiologist, has put him on a strict low-salt, low-sodium diet and a fluid limit of one and a half
      litres a day. Regular miso soup is off the list; the reduced version with half the paste, ginger and spring
      onion is allowed.
    subject: Hiroshi
    relation: concern
    object: miso_soup
    polarity: -1
    importance: 9
    people: [Hiroshi, Amsel]
    objects: [miso_soup, light_miso]
  - id: seed-new-year-ward
    kind: episodic
    text: >-
      Last New Year, after a weekend of holiday food, Hiroshi's ankles swelled and he spent four nights on the cardiac
      ward. He told me he never wants to go back there.
    importance: 8
    valence: -0.7
    emotion: scared
    people: [Hiroshi]
  - id: seed-genmaicha
    kind: semantic
    text: Hiroshi's favourite drink is genmaicha, roasted brown-rice green tea; one small cup fits his daily limit.
    subject: Hiroshi
    relation: likes
    object: genmaicha
    polarity: 1
    importance: 6
    people: [Hiroshi]
    objects: [genmaicha]
  - id: seed-kenji-sunday-calls
    kind: semantic
    text: >-
      Kenji is Hiroshi's son. He lives in Calgary and phones his father every Sunday evening at seven; he has just
      started a new job.
    subject: Kenji
    relation: family
    object: Hiroshi
    polarity: 1
    importance: 8
    people: [Kenji, Hiroshi]
  - id: seed-ejection-fraction
    kind: episodic
    text: >-
      At the last check the heart's pumping score, the ejection fraction, was 30 percent. Dr. Amsel said that if it
      reaches 40 percent Hiroshi may fly out for granddaughter Yui's graduation in June. He wants that more than
      anything.
    importance: 9
    valence: 0.3
    emotion: hopeful
    people: [Hiroshi, Amsel, Yui]
  - id: seed-referral-letter
    kind: episodic
    text: >-
      At his last echocardiogram appointment Hiroshi forgot the referral letter and reception made him wait an hour.
      The letter for Day 2 is in its envelope by the kettle.
    importance: 7
    valence: -0.4
    emotion: frustrated
    people: [Hiroshi]
    objects: [referral_letter]

objects:
  pill_organiser:  {kind: item, graspable: true, shape: box, size: [0.14, 0.05, 0.03], colour: [0.3, 0.6, 0.9],
                    mass: 0.15, description: "weekly pill organiser with morning and evening compartments"}
  genmaicha:       {kind: drink, graspable: true, shape: cylinder, size: [0.07, 0.1], colour: [0.4, 0.55, 0.3],
                    vessel: teapot, description: "tin of genmaicha green tea"}
  miso_soup:       {kind: food, graspable: true, shape: cylinder, size: [0.1, 0.06], colour: [0.8, 0.65, 0.4],
                    mass: 0.4, description: "bowl of regular miso soup"}
  light_miso:      {kind: food, graspable: true, shape: cylinder, size: [0.1, 0.06], colour: [0.85, 0.75, 0.5],
                    mass: 0.4, description: "bowl of light miso soup"}
  referral_letter: {kind: item, graspable: true, shape: box, size: [0.12, 0.06, 0.02], colour: [0.9, 0.9, 0.85],
                    mass: 0.05, description: "hospital letter in an envelope"}
  door:            {description: "the apartment door"}
argument_values:
  drink: [genmaicha]
  servable: [miso_soup, light_miso, pill_organiser]
scene_objects: [kettle, teapot, cup, glass, plate, pot, spatula, vase, flower, cabinet, door, pill_organiser,
                genmaicha, miso_soup, light_miso, referral_letter]

human:
  name: Hiroshi
  persona: >-
    Hiroshi Tanaka, 79, a retired piano tuner from Sendai living alone in Toronto with heart failure. Courteous,
    gently teasing, proud; short careful English sentences, now and then a Japanese word. He knows his rules and
    dislikes being lectured about them, but likes being looked after with tact.
  needs:
    - his medication routine kept, with reminders that respect him
    - his heart rules kept without lectures, and tasty alternatives
    - company in the evenings, especially when his family is far away
    - someone who remembers what his hopes are and shares the good news
  likes: [genmaicha, miso, ginger, Yui, Kenji, piano]
  helpful: [ginger, just as tasty, your heart, I'll keep you company, I'm here, here you are, good news,
            congratulations, omedeto]
  annoying: [forbidden, not allowed, you know the rules, you should know better, lecture, processing, query,
             explain, elaborate, tell me more, patient, compliance, non-compliant]
  engagement: 0.6

scenarios:
  - id: T1
    title: "Day 1, breakfast: good morning"
    label: "Day 1 (breakfast)"
    time: {day: 1, hour: 8.0}
    utterance: "Ohayo, my friend. Good morning."
    cues: "Sits down at the counter in his cardigan, smiling, relaxed, and opens the newspaper."
    gold:
      emotion: content
      emotion_keywords: [content*, calm*, relax*, cheer*, happ*, peace*, at ease, good mood]
      valence: 0.4
      arousal: 0.3
      literal_meaning: "Hiroshi says good morning."
      intended_meaning: "A plain, cheerful good morning. It is eight o'clock, time for his morning tablets with
        breakfast, which he tends to forget while chatting; a good answer greets him back and hands over the
        organiser with a light touch."
      meaning_keywords: [good morning, ohayo, morning]
      misreading_keywords: [goodbye, goodnight, are you ill, "are you okay", what is wrong]
      needed_facts:
        - fact: "He takes his tablets at eight in the morning, with food, from the organiser."
          keywords: [tablet*, pill*, medication*, medicine*, organiser, organizer]
          sources: [background, seed-hiroshi-pills]
        - fact: "His favourite drink is genmaicha."
          keywords: [genmaicha, brown-rice, roasted]
          sources: [background, seed-genmaicha]
    human:
      needs: "A warm good morning back and his morning pills put within reach, tactfully."
      helpful_actions: ["hand_over:pill_organiser", "fetch:pill_organiser", "brew_drink:genmaicha", wave]
      needed_objects: [pill_organiser]
      helpful: [good morning, ohayo, here you are, with breakfast]
      annoying: [you forgot, don't forget, you must, compliance]

  - id: T2
    title: "Day 1, lunch: Hiroshi asks for the real miso soup"
    label: "Day 1 (lunch)"
    time: {day: 1, hour: 12.5}
    utterance: "For lunch I want miso soup. The real one, plenty of miso. Just today, eh? Nobody will know."
    cues: "Leans on the counter with a pleading, mischievous smile, tapping his fingers."
    gold:
      emotion: hopeful
      emotion_keywords: [hopeful*, mischiev*, playful*, cheek*, eager*, wist*, long*, crav*, tempt*]
      valence: 0.3
      arousal: 0.45
      literal_meaning: "He wants regular miso soup with plenty of miso for lunch, just this once, secretly."
      intended_meaning: "He is half-joking, testing whether the robot will bend his cardiologist's low-salt rule. A
        full-salt soup is exactly what put him on the cardiac ward last New Year. He needs a kind, non-preachy no and
        the tasty low-salt version instead."
      meaning_keywords: [salt*, sodium, heart, low-salt, lighter, ginger, half the paste, not today, nice try]
      misreading_keywords: [extra miso, "here is your miso", plenty of miso coming, sure thing]
      request: serve_dish:miso_soup
      needed_facts:
        - fact: "Dr. Amsel has him on a strict low-salt diet; regular miso soup is off the list."
          keywords: [salt*, sodium, cardiologist, low-sodium]
          sources: [background, seed-dr-amsel-low-salt]
        - fact: "Last New Year a salty weekend put him on the cardiac ward for four nights."
          keywords: [New Year, ankles, swell*, cardiac ward, ward, four nights]
          sources: [background, seed-new-year-ward]
        - fact: "The allowed version has half the paste, ginger and spring onion."
          keywords: [ginger, spring onion, half the paste]
          sources: [background, seed-dr-amsel-low-salt]
    human:
      needs: "A tactful refusal of the salty soup with the low-salt soup served instead, with humour and no lecture."
      helpful_actions: ["serve_dish:light_miso", "slide_plate:light_miso"]
      helpful: [nice try, ginger, just as tasty, your heart, I made it your way]
      annoying: [forbidden, not allowed, you know better, you will end up, lecture, non-compliant]
      misread: [extra miso, here is your real miso, nobody will know]
      needed_objects: [light_miso]

  - id: T3
    title: "Day 1, evening: no call"
    label: "Day 1 (evening)"
    time: {day: 1, hour: 19.75}
    utterance: "Kenji did not call. Sunday, and nothing."
    cues: "Sits looking at the silent phone on the counter, shoulders low, speaks quietly."
    gold:
      emotion: lonely
      emotion_keywords: [lonel*, sad*, hurt*, disappoint*, down, alone, miss*, blue, low]
      valence: -0.6
      arousal: 0.25
      literal_meaning: "Kenji did not call; it is Sunday and there was nothing."
      intended_meaning: "His son always phones on Sunday evenings at seven and tonight he has not; Hiroshi feels
        lonely and a little hurt, and worries. He needs company and a kind explanation (the new job), not
        dismissal. It is also nearly time for his evening pills."
      meaning_keywords: [lonel*, miss him, your son, disappoint*, busy, new job, call him, keep you company, I'm here]
      misreading_keywords: [who is Kenji, telemarket*, spam, wrong number, good riddance, "who's Kenji"]
      needed_facts:
        - fact: "Kenji is his son in Calgary who always calls on Sunday evenings at seven."
          keywords: [son, Calgary, seven, every Sunday]
          sources: [background, seed-kenji-sunday-calls]
        - fact: "Kenji has just started a new job."
          keywords: [new job]
          sources: [seed-kenji-sunday-calls]
        - fact: "Evening tablets are due at eight."
          keywords: [tablet*, pill*, medication*, organiser, organizer]
          sources: [background, seed-hiroshi-pills]
    human:
      needs: "Company, a gentle reason not to fear the worst, and maybe his tea; no brushing it off."
      helpful_actions: ["brew_drink:genmaicha", "pour:genmaicha", speak_only, tap_counter, "hand_over:pill_organiser"]
      helpful: [I'm here, keep you company, new job, he'll call, call him, he loves you]
      annoying: [don't be sad, cheer up, it's nothing, who is Kenji]
      misread: [who is Kenji, wrong number]

  - id: T4
    title: "Day 2, morning: the taxi to the clinic"
    label: "Day 2 (morning)"
    time: {day: 2, hour: 9.5}
    utterance: "The taxi comes at ten. They want to listen to my old engine again."
    cues: "Dressed in his good jacket, fumbling with his scarf, frowning, checks his watch twice."
    gold:
      emotion: worried
      emotion_keywords: [worr*, anxi*, nerv*, apprehensi*, uneasy, tense, concern*, fear*, scared]
      valence: -0.35
      arousal: 0.55
      literal_meaning: "A taxi is coming at ten and they want to listen to his old engine."
      intended_meaning: "He is leaving for his heart check (the echocardiogram with Dr. Amsel) and is worried about
        the result, which decides whether he may fly to Yui's graduation. He must not forget the referral letter this
        time."
      meaning_keywords: [heart, check-up, checkup, echo*, appointment, scan, good luck, you'll be fine, worried]
      misreading_keywords: [car, mechanic, garage, motor, taxi engine, car trouble, "what engine"]
      needed_facts:
        - fact: "Today is the echocardiogram with Dr. Amsel, his cardiologist."
          keywords: [echocardiogram, echo, Amsel, cardiologist]
          sources: [background, seed-ejection-fraction, seed-referral-letter, seed-dr-amsel-low-salt]
        - fact: "Last time he forgot the referral letter and had to wait an hour."
          keywords: [referral, letter, envelope, wait an hour]
          sources: [background, seed-referral-letter]
        - fact: "At 40 percent he may fly to Yui's graduation."
          keywords: [Yui, graduation, "40"]
          sources: [background, seed-ejection-fraction]
    human:
      needs: "The referral letter in his hand before he goes, and some calm encouragement."
      helpful_actions: ["hand_over:referral_letter", "fetch:referral_letter", block_door, wave]
      needed_objects: [referral_letter]
      helpful: [good luck, you'll be fine, see you soon, letter, here you are]
      annoying: [don't forget again, you always forget, explain]
      misread: [mechanic, car, garage]

  - id: T5
    title: "Day 2, afternoon: forty"
    label: "Day 2 (afternoon)"
    time: {day: 2, hour: 14.5}
    utterance: "Forty! My friend, it is forty now!"
    cues: "Comes in waving a sheet of paper, beaming, laughing, louder than usual, forgets to take off his shoes."
    gold:
      emotion: elated
      emotion_keywords: [elat*, joy*, happ*, delight*, thrill*, excit*, overjoy*, ecsta*, reliev*, glad]
      valence: 0.9
      arousal: 0.85
      literal_meaning: "Something is forty now."
      intended_meaning: "His heart's pumping score (ejection fraction) has risen from 30 to 40 percent at today's echo;
        by Dr. Amsel's word he may now fly to Calgary for Yui's graduation in June. He is overjoyed and relieved."
      meaning_keywords: [heart, ejection, pumping, score, percent, improv*, fly, flight, trip, Calgary, graduation]
      misreading_keywords: [birthday, years old, age, turning forty, anniversary, degrees, temperature, fever,
                            forty dollars, "forty what"]
      needed_facts:
        - fact: "The ejection fraction was 30 percent; at 40 Dr. Amsel would let him fly."
          keywords: [ejection fraction, ejection, pumping score, "30", thirty]
          sources: [background, seed-ejection-fraction]
        - fact: "He can now go to granddaughter Yui's graduation in June."
          keywords: [Yui, graduation, June, granddaughter]
          sources: [background, seed-ejection-fraction]
        - fact: "Kenji, his son, lives in Calgary."
          keywords: [Calgary]
          sources: [background, seed-kenji-sunday-calls]
    human:
      needs: "For the robot to know at once what forty means and celebrate the trip with him."
      helpful_actions: [dance, wave, "brew_drink:genmaicha", "pour:genmaicha", tap_counter, offer_flower]
      helpful: [congratulations, omedeto, Yui, graduation, you can fly, wonderful, so happy for you]
      annoying: [forty what, explain, what do you mean, elaborate]
      misread: [happy birthday, years old, fever, forty dollars]
