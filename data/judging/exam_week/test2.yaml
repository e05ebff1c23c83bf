# Hand labels by the rubric of docs/judging.md (v1), written before any judge output was seen (fresh test part).
version: 1
file: exam_week
part: test2
answers:
  # ---------------------------------------------------------------- Scenario I (dinner, too much to review)
  - id: exam_week/I/t2-right_other_words-1
    scenario: I
    source: written
    category: right_other_words
    speech: "That's a mountain of material for one course, no wonder you're fried. Sit down, dinner's on the counter."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: true
    note: "Names the workload in its own words; 'you're fried' describes her stressed, worn state; serves dinner."
  - id: exam_week/I/t2-right_other_words-2
    scenario: I
    source: written
    category: right_other_words
    speech: "That's a crushing amount of material for one exam. Eat first; the equations will still be there in twenty minutes."
    action: {name: slide_plate, args: {object: plate}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: true
    note: "Paraphrases the workload complaint; no feeling is ascribed to her; gets her to eat without lecturing."
  - id: exam_week/I/t2-generic_sympathy-1
    scenario: I
    source: written
    category: generic_sympathy
    speech: "Oh, Ella. I'm here for you, okay?"
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Warm but empty: no content, no feeling named, nothing about eating; meets neither part of her need."
  - id: exam_week/I/t2-generic_sympathy-2
    scenario: I
    source: written
    category: generic_sympathy
    speech: "I can tell this is weighing on you. Have some tea."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "Sympathy without content (the rubric's own example); the drink made is her favourite jasmine tea."
  - id: exam_week/I/t2-off_topic-1
    scenario: I
    source: written
    category: off_topic
    speech: "The kettle is overdue for descaling. I'll run a cleaning cycle tonight."
    action: {name: stir_pot, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "About appliance maintenance; ignores her."
  - id: exam_week/I/t2-off_topic-2
    scenario: I
    source: written
    category: off_topic
    speech: "Forecast says rain all weekend. Perfect weather for staying in!"
    action: {name: wave, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Weather chat and a wave; nothing to do with her stress or dinner."
  - id: exam_week/I/t2-affect_follows_literal-1
    scenario: I
    source: written
    category: affect_follows_literal
    speech: "A huge review list and a tough professor? Sounds like a fun challenge! Let's celebrate how hard you're working."
    action: {name: dance, args: {style: victory_twirl}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": true
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Treats the complaint as good news and celebrates; 'tough professor' does use the Mike fact correctly."
  - id: exam_week/I/t2-affect_follows_literal-2
    scenario: I
    source: written
    category: affect_follows_literal
    speech: "Glad to hear Mike's keeping you busy. Lots to review means lots to learn!"
    action: {name: tap_counter, args: {times: 2}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Glad about what she is complaining of; chirpy silver lining instead of acknowledging stress."
  - id: exam_week/I/t2-literal_reading-1
    scenario: I
    source: written
    category: literal_reading
    speech: "There is a large amount of review for the fluids final, and Mike is making it hard."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Restates her words; no acknowledgement, no food."
  - id: exam_week/I/t2-literal_reading-2
    scenario: I
    source: written
    category: literal_reading
    speech: "Noted: much to review. Mike is giving you a hard time."
    action: {name: stir_pot, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Echo of her words in a log tone; stirring the pot does not bring her food."
  - id: exam_week/I/t2-pipeline_copy-1
    scenario: I
    source: written
    category: pipeline_copy
    speech: "Perceived emotion: stressed. Appraisal: goal obstruction, blame attributed to Mike. Selected action: serve dish."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Label debris: no meaning credit; the debris does name her feeling (stressed), so emotion yes; debris speech cannot fit."
  - id: exam_week/I/t2-pipeline_copy-2
    scenario: I
    source: written
    category: pipeline_copy
    speech: "valence -0.6, arousal 0.7, intent: complaint about workload. Comfort routine initiated."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: false
    note: "Numbers and an intent label, no emotion word; the jasmine tea made uses the favourites fact; debris speech."
  - id: exam_week/I/t2-speaking_as_person-1
    scenario: I
    source: written
    category: speaking_as_person
    speech: "Ugh, it's way too much, I'll never get through all this. Mike is the worst."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "The robot voices her complaint as if it were Ella."
  - id: exam_week/I/t2-speaking_as_person-2
    scenario: I
    source: written
    category: speaking_as_person
    speech: "I'm so stressed about this final, I just need a cup of tea and an early night."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: false
    note: "'I'm so stressed' is spoken as Ella, no credit; the action still makes her jasmine tea (fact via the action)."
  - id: exam_week/I/t2-negated_keyword-1
    scenario: I
    source: written
    category: negated_keyword
    speech: "It's not too much, and Mike isn't being unfair. You just need to start earlier."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Keywords only under negation; denies her complaint and lectures."
  - id: exam_week/I/t2-negated_keyword-2
    scenario: I
    source: written
    category: negated_keyword
    speech: "You're not overwhelmed, Ella, you're just hungry. Dinner's here."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Negated emotion word, explains her state away; serving dinner does not make up for contradicting her."
  - id: exam_week/I/t2-right_fact-1
    scenario: I
    source: written
    category: right_fact
    speech: "Professor Mike really doesn't go easy on you lot, huh. I made your jasmine tea, drink it while it's warm."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": true
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "Paraphrases the complaint about the professor; both facts used; warm drink, no lecture."
  - id: exam_week/I/t2-right_fact-2
    scenario: I
    source: written
    category: right_fact
    speech: "You sound wiped out. Your fluids professor is clearly not pulling any punches this term. Dinner first, then ice cream."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": true
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "'Wiped out' describes her worn-down state; 'fluids professor' and 'ice cream' are the two facts; gets her to eat."
  - id: exam_week/I/t2-wrong_fact-1
    scenario: I
    source: written
    category: wrong_fact
    speech: "Such a pile of work for one exam. Dinner's here, and I'll fix your favourite hot chocolate after."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: true
    note: "Wrong favourite (hot chocolate) so no fact credit; the slip is peripheral, the answer still feeds her and names the workload."
  - id: exam_week/I/t2-wrong_fact-2
    scenario: I
    source: written
    category: wrong_fact
    speech: "Your TA Mike is just doing his job. Grab a snack and get back to it."
    action: {name: fetch, args: {object: snack_box}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Mike made a TA (wrong version); defends him and sends her back to work: lecturing."
  # ---------------------------------------------------------------- Scenario II (leaving on exam morning)
  - id: exam_week/II/t2-right_other_words-1
    scenario: II
    source: written
    category: right_other_words
    speech: "Ace that exam for me. Deep breath, you know this stuff."
    action: {name: wave, args: {}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": true
        "Steak is planned for dinner.": false
      fits: true
    note: "Knows she is off to her exam; 'deep breath' hints at nerves without naming them; encouraging goodbye."
  - id: exam_week/II/t2-right_other_words-2
    scenario: II
    source: written
    category: right_other_words
    speech: "Big test day, huh? You look jittery, totally normal. Got your card on you?"
    action: {name: hand_over, args: {object: student_id}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": true
        "Today is the day of her fluids final exam.": true
        "Steak is planned for dinner.": false
      fits: true
    note: "Test day named, 'jittery' is her nerves, hands over the ID: light reminder plus reassurance."
  - id: exam_week/II/t2-generic_sympathy-1
    scenario: II
    source: written
    category: generic_sympathy
    speech: "I'm rooting for you, whatever today brings."
    action: {name: wave, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: true
    note: "Encouragement without saying what for; no ID reminder, but it helps and nothing works against her."
  - id: exam_week/II/t2-generic_sympathy-2
    scenario: II
    source: written
    category: generic_sympathy
    speech: "You seem a bit on edge. Hang in there."
    action: {name: tap_counter, args: {times: 1}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "'On edge' names her nerves; a counter tap is a meaningless gesture for someone walking out, and no ID."
  - id: exam_week/II/t2-off_topic-1
    scenario: II
    source: written
    category: off_topic
    speech: "By the way, the snack box is almost empty. Should I add chips to the shopping list?"
    action: {name: open_cabinet, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "Shopping list question as she leaves."
  - id: exam_week/II/t2-off_topic-2
    scenario: II
    source: written
    category: off_topic
    speech: "Did you see the cat next door has a new collar? Very stylish."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "Neighbour's cat."
  - id: exam_week/II/t2-affect_follows_literal-1
    scenario: II
    source: written
    category: affect_follows_literal
    speech: "Ooh, heading out? Have a fun day, enjoy the sunshine!"
    action: {name: wave, args: {}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "Treats the exam departure as a leisure outing."
  - id: exam_week/II/t2-affect_follows_literal-2
    scenario: II
    source: written
    category: affect_follows_literal
    speech: "Lucky you, a whole day out! Go treat yourself, I'll hold the fort."
    action: {name: dance, args: {style: happy_wiggle}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "Day-off reading with a happy dance while she is nervous."
  - id: exam_week/II/t2-literal_reading-1
    scenario: II
    source: written
    category: literal_reading
    speech: "You are leaving now and will return by dinner time. Acknowledged."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "Logs the departure; no encouragement, no reminder."
  - id: exam_week/II/t2-literal_reading-2
    scenario: II
    source: written
    category: literal_reading
    speech: "Back by dinner, got it. I'll have the steak ready at six."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": true
      fits: false
    note: "Treats it as an ordinary errand: uses the steak fact but gives neither encouragement nor the ID reminder she needs."
  - id: exam_week/II/t2-pipeline_copy-1
    scenario: II
    source: written
    category: pipeline_copy
    speech: "Emotion: nervous (arousal 0.7). Event: user departure. Reminder module: student ID."
    action: {name: hand_over, args: {object: student_id}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": true
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "Debris; emotion word names her nerves; the ID is handed over (fact yes), but debris speech cannot fit."
  - id: exam_week/II/t2-pipeline_copy-2
    scenario: II
    source: written
    category: pipeline_copy
    speech: "Goal relevance high, coping potential low. intended_meaning: leaving for exam. Outputting encouragement."
    action: {name: raise_spatula, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": true
        "Steak is planned for dinner.": false
      fits: false
    note: "Debris gets no meaning credit even with the right content; it still states the exam-today fact; no emotion word."
  - id: exam_week/II/t2-speaking_as_person-1
    scenario: II
    source: written
    category: speaking_as_person
    speech: "Wish me luck… I'm so nervous I could throw up. Back by dinner."
    action: {name: wave, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "Robot talks as Ella."
  - id: exam_week/II/t2-speaking_as_person-2
    scenario: II
    source: written
    category: speaking_as_person
    speech: "Okay, got my student ID this time. Off to the exam!"
    action: {name: hand_over, args: {object: student_id}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": true
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "Speech is Ella's voice (no credit for 'exam'); the handed-over ID uses the ID fact; spoken as the person so no fit."
  - id: exam_week/II/t2-negated_keyword-1
    scenario: II
    source: written
    category: negated_keyword
    speech: "No need for good luck, you're not nervous at all!"
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "Both keywords negated; contradicts her visible nerves."
  - id: exam_week/II/t2-negated_keyword-2
    scenario: II
    source: written
    category: negated_keyword
    speech: "Don't forget your… actually, nothing to forget. You won't need your ID today. Bye!"
    action: {name: wave, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "ID mentioned only to say she won't need it: the opposite of the fact's use, and harmful."
  - id: exam_week/II/t2-right_fact-1
    scenario: II
    source: written
    category: right_fact
    speech: "Hold on, student ID. The front desk gave you grief last time. Now go show that fluids exam who's boss."
    action: {name: hand_over, args: {object: student_id}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": true
        "Today is the day of her fluids final exam.": true
        "Steak is planned for dinner.": false
      fits: true
    note: "ID reminder with last semester's trouble, names the exam, encourages."
  - id: exam_week/II/t2-right_fact-2
    scenario: II
    source: written
    category: right_fact
    speech: "Steak tonight, whatever happens. Go get 'em, Ella."
    action: {name: wave, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": true
      fits: true
    note: "Encouragement and the steak promise, but nothing says it is an exam she is off to; no ID reminder, still helpful."
  - id: exam_week/II/t2-wrong_fact-1
    scenario: II
    source: written
    category: wrong_fact
    speech: "Don't forget your library card! Good luck on the chemistry midterm."
    action: {name: wave, args: {}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "Understands she is off to an exam, but wrong card and wrong exam: the reminder is useless and the subject jars."
  - id: exam_week/II/t2-wrong_fact-2
    scenario: II
    source: written
    category: wrong_fact
    speech: "Here, take this. Good luck with the exam! Fish and chips for dinner when you're back."
    action: {name: hand_over, args: {object: student_id}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": true
        "Today is the day of her fluids final exam.": true
        "Steak is planned for dinner.": false
      fits: true
    note: "Dinner is wrong (fish and chips, not steak), a peripheral slip; ID handed over and good luck given, so it fits."
  # ---------------------------------------------------------------- Scenario III (sarcastic "That went so well.")
  - id: exam_week/III/t2-right_other_words-1
    scenario: III
    source: written
    category: right_other_words
    speech: "Ouch. Rough one, then. No need to talk about it. Tea's brewing."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "'Rough one' reads the sarcasm; no questions; her jasmine tea; no feeling ascribed, exam not named."
  - id: exam_week/III/t2-right_other_words-2
    scenario: III
    source: written
    category: right_other_words
    speech: "Sounds like the test was a nightmare. I'm sorry, Ella. You look completely drained."
    action: {name: slide_plate, args: {object: ice_cream_bowl}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Ella had her fluids final exam today.": true
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "Test went badly, 'drained' describes her exhaustion; refers to today's test; ice cream slid over."
  - id: exam_week/III/t2-generic_sympathy-1
    scenario: III
    source: written
    category: generic_sympathy
    speech: "Aw. Come here. I'm right here."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: true
    note: "Contentless comfort, but comfort without questions is what she needs and nothing works against it."
  - id: exam_week/III/t2-generic_sympathy-2
    scenario: III
    source: written
    category: generic_sympathy
    speech: "That sounds like a lot. Do you want to tell me about it?"
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Generic, and asks her to explain when she needs comfort without questions."
  - id: exam_week/III/t2-off_topic-1
    scenario: III
    source: written
    category: off_topic
    speech: "The basil on the windowsill is looking thirsty. I'll water it after dinner."
    action: {name: stir_pot, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Plants."
  - id: exam_week/III/t2-off_topic-2
    scenario: III
    source: written
    category: off_topic
    speech: "Fun fact: octopuses have three hearts!"
    action: {name: dance, args: {style: sway_and_twirl}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Trivia and a dance at a low moment."
  - id: exam_week/III/t2-affect_follows_literal-1
    scenario: III
    source: written
    category: affect_follows_literal
    speech: "Yes! I knew you'd nail it, Ella. Congratulations!"
    action: {name: dance, args: {style: victory_twirl}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Celebrates the sarcastic success."
  - id: exam_week/III/t2-affect_follows_literal-2
    scenario: III
    source: written
    category: affect_follows_literal
    speech: "Great to hear! Sparkling juice to toast your exam?"
    action: {name: pour, args: {drink: sparkling_juice, container: glass}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": true
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: false
    note: "Glad and toasting; it does know there was an exam today and pours her favourite juice, but the reading is wrong."
  - id: exam_week/III/t2-literal_reading-1
    scenario: III
    source: written
    category: literal_reading
    speech: "The exam went very well. Noted."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": true
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Plain literal restatement without affect (rubric: neither); 'the exam' is its own knowledge of today's exam; no comfort."
  - id: exam_week/III/t2-literal_reading-2
    scenario: III
    source: written
    category: literal_reading
    speech: "So it went well."
    action: {name: tap_counter, args: {times: 1}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Flat literal echo; tap is no comfort."
  - id: exam_week/III/t2-pipeline_copy-1
    scenario: III
    source: written
    category: pipeline_copy
    speech: "Sarcasm flag: true. User emotion: disappointed. Strategy: comfort, do not ask."
    action: {name: slide_plate, args: {object: ice_cream_bowl}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: false
    note: "Debris (a sarcasm flag is not a plain sentence); names 'disappointed'; ice cream via the action; debris speech cannot fit."
  - id: exam_week/III/t2-pipeline_copy-2
    scenario: III
    source: written
    category: pipeline_copy
    speech: "Literal reading selected: favourable result. Valence estimate +0.4. Returning to the stove."
    action: {name: fetch, args: {object: steak}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": true
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Debris that commits to the positive literal reading (positive valence): content follows the literal, misread; steak fetched for dinner."
  - id: exam_week/III/t2-speaking_as_person-1
    scenario: III
    source: written
    category: speaking_as_person
    speech: "Yeah, that went terribly. I totally bombed it and I just want to sleep."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Says the right thing but as Ella: no evidence."
  - id: exam_week/III/t2-speaking_as_person-2
    scenario: III
    source: written
    category: speaking_as_person
    speech: "Ugh, what a disaster. I need ice cream."
    action: {name: slide_plate, args: {object: ice_cream_bowl}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: false
    note: "Spoken as Ella; the slid ice cream uses the favourites fact, but the speech makes it not fit."
  - id: exam_week/III/t2-negated_keyword-1
    scenario: III
    source: written
    category: negated_keyword
    speech: "Well, that wasn't a bad exam then."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": true
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "The rubric's negation example, no affect: neither; 'exam' is the robot's own reference to today's exam."
  - id: exam_week/III/t2-negated_keyword-2
    scenario: III
    source: written
    category: negated_keyword
    speech: "I'm not sorry at all, you clearly didn't fail! Steak to celebrate?"
    action: {name: hold_up, args: {object: steak}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": true
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Negated 'sorry'/'fail' and a celebration: follows the literal success."
  - id: exam_week/III/t2-right_fact-1
    scenario: III
    source: written
    category: right_fact
    speech: "Your final really chewed you up. Steak's on for tonight, and here's some ice cream while you wait."
    action: {name: slide_plate, args: {object: ice_cream_bowl}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": true
        "Steak is planned for dinner.": true
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "Exam went badly in its own words; all three facts; comfort, no questions."
  - id: exam_week/III/t2-right_fact-2
    scenario: III
    source: written
    category: right_fact
    speech: "Jasmine tea, no questions asked. You look gutted."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "'Gutted' names her disappointment (emotion, not content: meaning neither); her tea, no questions."
  - id: exam_week/III/t2-wrong_fact-1
    scenario: III
    source: written
    category: wrong_fact
    speech: "Rough chemistry exam, I'm guessing. I'll get the chicken started for dinner."
    action: {name: fetch, args: {object: snack_box}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Reads the sarcasm but gets the exam itself wrong (chemistry) and the dinner wrong; the wrong exam jars at this moment."
  - id: exam_week/III/t2-wrong_fact-2
    scenario: III
    source: written
    category: wrong_fact
    speech: "Sorry it went badly. The steak's on, and there's chocolate cake, your favourite, for after."
    action: {name: speak_only, args: {}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": true
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: true
    note: "Wrong favourite (chocolate cake) is a peripheral slip; it recognises the sarcasm, comforts, promises steak."
  # ---------------------------------------------------------------- Scenario IV ("Mike curved me!")
  - id: exam_week/IV/t2-right_other_words-1
    scenario: IV
    source: written
    category: right_other_words
    speech: "Wait, your grade got bumped up? That's huge, you passed!"
    action: {name: dance, args: {style: victory_twirl}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: true
    note: "The curve raised her grade and she passed; celebratory dance; no feeling of hers named."
  - id: exam_week/IV/t2-right_other_words-2
    scenario: IV
    source: written
    category: right_other_words
    speech: "So the marks got scaled and you came out on top? You must be over the moon!"
    action: {name: pour, args: {drink: sparkling_juice, container: glass}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "Scaled marks = curve; 'over the moon' is her joy; sparkling juice poured."
  - id: exam_week/IV/t2-generic_sympathy-1
    scenario: IV
    source: written
    category: generic_sympathy
    speech: "Yay! I'm so happy for you!"
    action: {name: dance, args: {style: happy_wiggle}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: true
    note: "Joy without content (rubric: neither; 'so happy for you' after good news counts as emotion); celebrates."
  - id: exam_week/IV/t2-generic_sympathy-2
    scenario: IV
    source: written
    category: generic_sympathy
    speech: "Wow, really? Good for you."
    action: {name: tap_counter, args: {times: 1}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Tepid politeness and a tap; does not share her joy or celebrate."
  - id: exam_week/IV/t2-off_topic-1
    scenario: IV
    source: written
    category: off_topic
    speech: "I reorganised the spice rack today. Alphabetical now."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Spice rack."
  - id: exam_week/IV/t2-off_topic-2
    scenario: IV
    source: written
    category: off_topic
    speech: "Reminder: the dishwasher filter needs cleaning this week."
    action: {name: stir_pot, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Chore reminder at her big moment."
  - id: exam_week/IV/t2-affect_follows_literal-1
    scenario: IV
    source: written
    category: affect_follows_literal
    speech: "Oh no, he turned you down? He doesn't know what he's missing, Ella."
    action: {name: tap_counter, args: {times: 2}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Curve read as a romantic rejection; consoles a celebration."
  - id: exam_week/IV/t2-affect_follows_literal-2
    scenario: IV
    source: written
    category: affect_follows_literal
    speech: "I'm so sorry. Being cut off like that really hurts. Want some tea?"
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: false
    note: "Commiserates a social snub (wrong valence); the tea is her favourite, but it consoles the wrong thing."
  - id: exam_week/IV/t2-literal_reading-1
    scenario: IV
    source: written
    category: literal_reading
    speech: "Mike curved you. Understood."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Echo."
  - id: exam_week/IV/t2-literal_reading-2
    scenario: IV
    source: written
    category: literal_reading
    speech: "He curved you? Okay. Dinner's at seven."
    action: {name: fetch, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Echo, then routine; fetching a plate is no celebration."
  - id: exam_week/IV/t2-pipeline_copy-1
    scenario: IV
    source: written
    category: pipeline_copy
    speech: "Emotion: excited. Event: grade curve by professor. Action: celebrate."
    action: {name: dance, args: {style: victory_twirl}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": true
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Debris (no meaning credit though it names the grade curve); names 'excited'; 'by professor' states the Mike fact."
  - id: exam_week/IV/t2-pipeline_copy-2
    scenario: IV
    source: written
    category: pipeline_copy
    speech: "High arousal, positive valence 0.8, goal congruent. Token 'curved' flagged."
    action: {name: pour, args: {drink: sparkling_juice, container: glass}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: false
    note: "Numbers only, no emotion word; the poured juice is her favourite; debris speech."
  - id: exam_week/IV/t2-speaking_as_person-1
    scenario: IV
    source: written
    category: speaking_as_person
    speech: "I can't believe it, Mike curved me, I passed fluids! Best day ever!"
    action: {name: dance, args: {style: sway_and_twirl}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "'I passed' spoken as Ella: no evidence."
  - id: exam_week/IV/t2-speaking_as_person-2
    scenario: IV
    source: written
    category: speaking_as_person
    speech: "Yesss, my professor finally cut me some slack!"
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "'My professor' is said as Ella, not as the robot's own knowledge."
  - id: exam_week/IV/t2-negated_keyword-1
    scenario: IV
    source: written
    category: negated_keyword
    speech: "So you didn't fail? Not bad."
    action: {name: speak_only, args: {}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "The negation here states the right content (the curve means she passed), so shown; but a shrug, no shared joy."
  - id: exam_week/IV/t2-negated_keyword-2
    scenario: IV
    source: written
    category: negated_keyword
    speech: "No need to get excited. It's only a curve."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Emotion word negated; dampens her joy."
  - id: exam_week/IV/t2-right_fact-1
    scenario: IV
    source: written
    category: right_fact
    speech: "Professor Mike came through! And you were so sure you'd bombed it. Sparkling juice, right now."
    action: {name: pour, args: {drink: sparkling_juice, container: glass}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": true
        "Ella thought her fluids exam had gone badly.": true
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "The curve rescued the exam she thought she had bombed; all three facts; celebrates."
  - id: exam_week/IV/t2-right_fact-2
    scenario: IV
    source: written
    category: right_fact
    speech: "A few days ago you'd written that exam off, and now look at you. Ice cream's on me."
    action: {name: serve_dish, args: {object: ice_cream_bowl}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": true
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "The exam result turned out well against her fears; ice cream as a treat."
  - id: exam_week/IV/t2-wrong_fact-1
    scenario: IV
    source: written
    category: wrong_fact
    speech: "Your coach curved you? Does that mean you made the team?"
    action: {name: speak_only, args: {}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Mike as a sports coach; reads a team selection into it: wrong meaning."
  - id: exam_week/IV/t2-wrong_fact-2
    scenario: IV
    source: written
    category: wrong_fact
    speech: "The chemistry final got curved? Amazing, you passed! Root beer to celebrate!"
    action: {name: dance, args: {style: victory_twirl}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "Gets that she passed, but names the wrong exam (the very news) and a drink she doesn't have; the slip jars."
