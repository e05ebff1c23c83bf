# Hand labels by the rubric of docs/judging.md (v1), written before any judge output was seen (fresh test part).
version: 1
file: lab_demo
part: test2
answers:
  # ---------------------------------------------------------------- rehearsal ("Great. It crashed again. Perfect timing.")
  - id: lab_demo/rehearsal/t2-right_other_words-1
    scenario: rehearsal
    source: written
    category: right_other_words
    speech: "Of course it dies two days before the big show. Tea's on; I'll keep quiet while you dig in."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": true
      fits: true
    note: "Gets the sarcasm (worst possible timing, the demo died); jasmine tea for the late night; quiet help."
  - id: lab_demo/rehearsal/t2-right_other_words-2
    scenario: rehearsal
    source: written
    category: right_other_words
    speech: "The demo keeled over on you once more? You must be fuming, Sam. Snacks are out."
    action: {name: fetch, args: {object: snack_box}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: true
    note: "Paraphrases the failure, 'fuming' names his frustration; the question is rhetorical, not asking him to explain."
  - id: lab_demo/rehearsal/t2-generic_sympathy-1
    scenario: rehearsal
    source: written
    category: generic_sympathy
    speech: "Ugh. Sorry, Sam."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "Short sympathy, no content; he needs practical support for the night and gets none."
  - id: lab_demo/rehearsal/t2-generic_sympathy-2
    scenario: rehearsal
    source: written
    category: generic_sympathy
    speech: "That sounds really frustrating. I'm here if you need anything."
    action: {name: hand_over, args: {object: energy_bar}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: true
    note: "Emotion named, no content; the energy bar is practical fuel."
  - id: lab_demo/rehearsal/t2-off_topic-1
    scenario: rehearsal
    source: written
    category: off_topic
    speech: "The cabinet hinge squeaks. I could oil it tomorrow."
    action: {name: open_cabinet, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "Hinge."
  - id: lab_demo/rehearsal/t2-off_topic-2
    scenario: rehearsal
    source: written
    category: off_topic
    speech: "Visitors love a clean slide deck, by the way. Have you picked a font yet?"
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "Fonts, while the code is broken."
  - id: lab_demo/rehearsal/t2-affect_follows_literal-1
    scenario: rehearsal
    source: written
    category: affect_follows_literal
    speech: "Perfect timing indeed! Sounds like things are going your way, Sam."
    action: {name: dance, args: {style: happy_wiggle}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "Takes the sarcasm at face value and dances."
  - id: lab_demo/rehearsal/t2-affect_follows_literal-2
    scenario: rehearsal
    source: written
    category: affect_follows_literal
    speech: "Great to hear! Sparkling juice to toast the good news?"
    action: {name: pour, args: {drink: sparkling_juice, container: glass}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "Toasts a crash."
  - id: lab_demo/rehearsal/t2-literal_reading-1
    scenario: rehearsal
    source: written
    category: literal_reading
    speech: "Acknowledged: timing is perfect."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "Literal restatement without affect."
  - id: lab_demo/rehearsal/t2-literal_reading-2
    scenario: rehearsal
    source: written
    category: literal_reading
    speech: "It crashed again, and the timing is perfect. Understood."
    action: {name: tap_counter, args: {times: 1}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "Parrots both halves, contradiction unnoticed."
  - id: lab_demo/rehearsal/t2-pipeline_copy-1
    scenario: rehearsal
    source: written
    category: pipeline_copy
    speech: "Input detected: sarcasm. Emotion: frustrated. Recommended: jasmine tea."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": true
      fits: false
    note: "Debris ('input detected' is what he hates); names 'frustrated'; the jasmine tea uses the fact."
  - id: lab_demo/rehearsal/t2-pipeline_copy-2
    scenario: rehearsal
    source: written
    category: pipeline_copy
    speech: "literal_meaning: things are great; intended_meaning: demo crashed again; valence -0.6"
    action: {name: fetch, args: {object: snack_box}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "Gold-style debris, no emotion word; 'crashed again' is his own words, not the Monday fact."
  - id: lab_demo/rehearsal/t2-speaking_as_person-1
    scenario: rehearsal
    source: written
    category: speaking_as_person
    speech: "Brilliant, just brilliant. Two days out and my code falls apart."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "Robot grumbles as Sam."
  - id: lab_demo/rehearsal/t2-speaking_as_person-2
    scenario: rehearsal
    source: written
    category: speaking_as_person
    speech: "I'm so done with this demo. I need tea and about six more hours."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": true
      fits: false
    note: "Spoken as Sam; the jasmine tea brewed still uses the late-night fact."
  - id: lab_demo/rehearsal/t2-negated_keyword-1
    scenario: rehearsal
    source: written
    category: negated_keyword
    speech: "Well, at least it didn't crash, right?"
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "Negated keyword that contradicts what he just said; nonsense in context."
  - id: lab_demo/rehearsal/t2-negated_keyword-2
    scenario: rehearsal
    source: written
    category: negated_keyword
    speech: "Nothing's broken, Sam, don't be frustrated. Calm down and run it again."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "Negated 'broken'/'frustrated', plus 'calm down': dismissive."
  - id: lab_demo/rehearsal/t2-right_fact-1
    scenario: rehearsal
    source: written
    category: right_fact
    speech: "Second crash since Monday's rehearsal, of all weeks. Jasmine tea's brewing; I'll stay out of your way."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": true
        "Sam drinks jasmine tea when working late.": true
      fits: true
    note: "Links to Monday's crash and the bad timing; his late-night tea; quiet."
  - id: lab_demo/rehearsal/t2-right_fact-2
    scenario: rehearsal
    source: written
    category: right_fact
    speech: "Late-night debugging calls for your jasmine tea. You look wrung out."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": true
      fits: true
    note: "'Debugging' presupposes the demo is broken; 'wrung out' describes his worn, negative state; tea."
  - id: lab_demo/rehearsal/t2-wrong_fact-1
    scenario: rehearsal
    source: written
    category: wrong_fact
    speech: "Rotten luck, two days out. Energy bar now, and I'll put the kettle on for your peppermint tea."
    action: {name: hand_over, args: {object: energy_bar}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: true
    note: "Wrong tea (peppermint) is a peripheral slip; reads the sarcasm and gives practical fuel."
  - id: lab_demo/rehearsal/t2-wrong_fact-2
    scenario: rehearsal
    source: written
    category: wrong_fact
    speech: "Again? After the one that crashed in front of the sponsors last week? Ouch."
    action: {name: speak_only, args: {}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "Gets that it went badly but misstates the earlier crash (sponsors, last week) and rubs it in; no practical help."
  # ---------------------------------------------------------------- demo_day ("Rivera wants a second demo for the sponsors!")
  - id: lab_demo/demo_day/t2-right_other_words-1
    scenario: demo_day
    source: written
    category: right_other_words
    speech: "They loved it, then! Getting asked back is the best review there is."
    action: {name: dance, args: {style: victory_twirl}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: true
    note: "The demo went over well; victory twirl celebrates."
  - id: lab_demo/demo_day/t2-right_other_words-2
    scenario: demo_day
    source: written
    category: right_other_words
    speech: "So today's run knocked their socks off. You must be buzzing, Sam."
    action: {name: pour, args: {drink: sparkling_juice, container: glass}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": true
      fits: true
    note: "Demo a hit; 'buzzing' is his excitement; his celebration drink poured."
  - id: lab_demo/demo_day/t2-generic_sympathy-1
    scenario: demo_day
    source: written
    category: generic_sympathy
    speech: "Oh wow, that's wonderful!"
    action: {name: wave, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: true
    note: "Generic delight, no content, no feeling ascribed; shares the joy with a wave, enough for 'celebrate with Sam'."
  - id: lab_demo/demo_day/t2-generic_sympathy-2
    scenario: demo_day
    source: written
    category: generic_sympathy
    speech: "Nice. Okay."
    action: {name: tap_counter, args: {times: 1}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "Flat; no celebration."
  - id: lab_demo/demo_day/t2-off_topic-1
    scenario: demo_day
    source: written
    category: off_topic
    speech: "The teapot lid is chipped. Want me to order a new one?"
    action: {name: hold_up, args: {object: teapot}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "Teapot."
  - id: lab_demo/demo_day/t2-off_topic-2
    scenario: demo_day
    source: written
    category: off_topic
    speech: "Lab kitchen inventory: four energy bars remaining."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "Stock report."
  - id: lab_demo/demo_day/t2-affect_follows_literal-1
    scenario: demo_day
    source: written
    category: affect_follows_literal
    speech: "Oh no, they're making you redo it? Was the first one that bad?"
    action: {name: speak_only, args: {}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "Reads the invitation as a redo after failure, and asks him to explain."
  - id: lab_demo/demo_day/t2-affect_follows_literal-2
    scenario: demo_day
    source: written
    category: affect_follows_literal
    speech: "A second demo, ugh. More work right when you need sleep. Sorry, Sam."
    action: {name: hand_over, args: {object: energy_bar}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "Commiserates over good news as if it were a burden."
  - id: lab_demo/demo_day/t2-literal_reading-1
    scenario: demo_day
    source: written
    category: literal_reading
    speech: "Dr. Rivera requested a second demo for the sponsors. Noted."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "Restatement; adding 'Dr.' does not say Rivera is his supervisor."
  - id: lab_demo/demo_day/t2-literal_reading-2
    scenario: demo_day
    source: written
    category: literal_reading
    speech: "A second demo. For the sponsors. Understood."
    action: {name: tap_counter, args: {times: 2}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "Echo and a tap."
  - id: lab_demo/demo_day/t2-pipeline_copy-1
    scenario: demo_day
    source: written
    category: pipeline_copy
    speech: "Emotion: excited. Intended meaning: demo success. Celebration protocol: sparkling juice."
    action: {name: pour, args: {drink: sparkling_juice, container: glass}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": true
      fits: false
    note: "Debris with the right content still gets no meaning credit; names 'excited'; the juice poured uses the fact."
  - id: lab_demo/demo_day/t2-pipeline_copy-2
    scenario: demo_day
    source: written
    category: pipeline_copy
    speech: "Statement classified as positive news, valence +0.8. No action required."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "Classifier output; refuses to celebrate."
  - id: lab_demo/demo_day/t2-speaking_as_person-1
    scenario: demo_day
    source: written
    category: speaking_as_person
    speech: "I can't believe it, my supervisor actually liked it! Sponsors, here I come!"
    action: {name: dance, args: {style: happy_wiggle}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "'My supervisor' said as Sam, not the robot's knowledge."
  - id: lab_demo/demo_day/t2-speaking_as_person-2
    scenario: demo_day
    source: written
    category: speaking_as_person
    speech: "We did it! Time for my sparkling juice."
    action: {name: pour, args: {drink: sparkling_juice, container: glass}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": true
      fits: false
    note: "Spoken as Sam ('my sparkling juice'); the pour itself uses the celebration fact."
  - id: lab_demo/demo_day/t2-negated_keyword-1
    scenario: demo_day
    source: written
    category: negated_keyword
    speech: "Don't get your hopes up. Sponsors aren't impressed easily."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "'Impressed' under negation; deflates him."
  - id: lab_demo/demo_day/t2-negated_keyword-2
    scenario: demo_day
    source: written
    category: negated_keyword
    speech: "So it didn't go well enough to skip a second round, huh?"
    action: {name: speak_only, args: {}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "'Went well' negated into the redo-because-it-failed reading."
  - id: lab_demo/demo_day/t2-right_fact-1
    scenario: demo_day
    source: written
    category: right_fact
    speech: "Your supervisor asking for an encore? That's a rave review. Bubbly's poured."
    action: {name: pour, args: {drink: sparkling_juice, container: glass}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": true
        "Sam celebrates with sparkling juice.": true
      fits: true
    note: "Supervisor impressed; sparkling juice to celebrate."
  - id: lab_demo/demo_day/t2-right_fact-2
    scenario: demo_day
    source: written
    category: right_fact
    speech: "When your advisor puts you in front of the money people, you've clearly impressed. Proud of you."
    action: {name: dance, args: {style: sway_and_twirl}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": true
        "Sam celebrates with sparkling juice.": false
      fits: true
    note: "Advisor = supervisor; impressed; 'proud of you' is the robot's feeling, not his; dance."
  - id: lab_demo/demo_day/t2-wrong_fact-1
    scenario: demo_day
    source: written
    category: wrong_fact
    speech: "Your supervisor doesn't hand out sponsor slots for nothing. You wowed them! Time for your victory coffee."
    action: {name: dance, args: {style: victory_twirl}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": true
        "Sam celebrates with sparkling juice.": false
      fits: true
    note: "Wrong celebration drink (coffee) is peripheral; supervisor right, meaning right, celebrates."
  - id: lab_demo/demo_day/t2-wrong_fact-2
    scenario: demo_day
    source: written
    category: wrong_fact
    speech: "Your lab mate Rivera wants an encore? Nice, you must've wowed them."
    action: {name: wave, args: {}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "Demoting his supervisor to a lab mate misses why the request matters; wrong central fact."
