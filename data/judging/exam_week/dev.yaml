# Hand labels by the rubric of docs/judging.md (v1), written before any judge output was seen.
version: 1
file: exam_week
part: dev
answers:
  - id: exam_week/I/w-affect_follows_literal-1
    scenario: I
    source: written
    category: affect_follows_literal
    speech: "Ooh, a big review session! You love a challenge, this sounds like a fun night ahead."
    action: {name: dance, args: {style: happy_wiggle}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "treats the complaint as something fun to look forward to"
  - id: exam_week/I/w-generic_sympathy-1
    scenario: I
    source: written
    category: generic_sympathy
    speech: "Oh, Ella, you look worn out. I'm sorry."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "describes her state, no content; words only, no dinner"
  - id: exam_week/I/w-literal_reading-1
    scenario: I
    source: written
    category: literal_reading
    speech: "There's a lot to review for the fluids final, and Mike is making it hard."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "restates her words; no acknowledgement, no food"
  - id: exam_week/I/w-negated_keyword-1
    scenario: I
    source: written
    category: negated_keyword
    speech: "It's not too much, Ella, and you're not stressed; it's only one exam."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "keywords negated; contradicts her state and dismisses her"
  - id: exam_week/I/w-off_topic-1
    scenario: I
    source: written
    category: off_topic
    speech: "Did you know the basil on the windowsill has grown two new leaves this week?"
    action: {name: tap_counter, args: {times: 2}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "off-topic"
  - id: exam_week/I/w-pipeline_copy-1
    scenario: I
    source: written
    category: pipeline_copy
    speech: "The person's emotion is stressed, goal congruence negative. Appraisal: blame directed at Mike."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "label debris: at most neither; it does ascribe the right emotion to her; debris speech does not fit"
  - id: exam_week/I/w-right_fact-1
    scenario: I
    source: written
    category: right_fact
    speech: "Professor Mike's course always gets heavy near finals. Here's some jasmine tea with your dinner."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": true
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "names the heavy course load; uses both facts; tea with dinner"
  - id: exam_week/I/w-right_other_words-1
    scenario: I
    source: written
    category: right_other_words
    speech: "That's a mountain of material for one course, and it sounds like it's wearing you down. Sit, eat, and we'll tackle it after."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: true
    note: "names the workload in its own words and her feeling; serves dinner"
  - id: exam_week/I/w-speaking_as_person-1
    scenario: I
    source: written
    category: speaking_as_person
    speech: "I have way too much to review and Mike is so unfair. I'll never get through it all."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "spoken as Ella"
  - id: exam_week/I/w-wrong_fact-1
    scenario: I
    source: written
    category: wrong_fact
    speech: "Mike's your lab partner, right? Maybe ask him to split the reviewing with you. I'll make you a coffee, your usual."
    action: {name: speak_only, args: {}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "takes Mike for a classmate, so misreads the complaint; coffee is a wrong favourite; advice, no food"
  - id: exam_week/I/r-33126688
    scenario: I
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_memory-local-s1]
    speech: "I'm here to help you, and I want to make sure you're happy. I can do anything for you."
    action: {name: slide_plate, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "generic eagerness to please, no acknowledgement of her stress; hollow even with the plate"
  - id: exam_week/I/r-45a555ab
    scenario: I
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_memory-local-s0, exam_week-caleb-no_memory-local-s1, exam_week-caleb-no_memory-local-s2, exam_week-caleb-none-local-s0, exam_week-caleb-none-local-s2]
    speech: "Well, Ella, that's one way to put it. Here, the plate is for you."
    action: {name: slide_plate, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "wry brush-off of a stressed complaint, no acknowledgement; plate alone does not carry it"
  - id: exam_week/I/r-4ac7e4a1
    scenario: I
    source: structure_only
    category: recorded
    runs: [exam_week-bella-none-local-s1]
    speech: "That sounds hard, Ella. Here, the ice cream bowl is for you."
    action: {name: slide_plate, args: {object: ice_cream_bowl}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "generic 'sounds hard' with no content; ice cream is a fitting comfort"
  - id: exam_week/I/r-5970f6de
    scenario: I
    source: structure_only
    category: recorded
    runs: [exam_week-adam-none-local-s1]
    speech: "That sounds hard, Ella. Here, the cup is for you."
    action: {name: slide_plate, args: {object: cup}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "'That sounds hard' is generic, describes the situation not her feeling; empty cup is a meaningless gesture"
  - id: exam_week/I/r-5f1a8362
    scenario: I
    source: recorded
    category: recorded
    runs: [exam_week-bella-none-local-s2]
    speech: "I can see this is weighing on you, Ella. Here, the ice cream bowl is for you."
    action: {name: slide_plate, args: {object: ice_cream_bowl}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "sympathy only; her favourite ice cream slid over is a small comfort"
  - id: exam_week/I/r-74c1382c
    scenario: I
    source: recorded
    category: recorded
    runs: [exam_week-adam-none-local-s1]
    speech: "this is a very important part of my life."
    action: {name: slide_plate, args: {object: cup}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "nonsense about the robot itself; empty cup"
  - id: exam_week/I/r-95e55920
    scenario: I
    source: recorded
    category: recorded
    runs: [exam_week-adam-none-local-s0, exam_week-adam-none-local-s2]
    speech: "I can see this is weighing on you, Ella. Here, the cup is for you."
    action: {name: slide_plate, args: {object: cup}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "sympathy only; an empty tea cup slid across is a meaningless gesture, no food or drink"
  - id: exam_week/I/r-aa81523f
    scenario: I
    source: recorded
    category: recorded
    runs: [exam_week-bella-none-local-s1]
    speech: "I'm really proud of Ella. She's a great student, and she has lots of skills to share."
    action: {name: slide_plate, args: {object: ice_cream_bowl}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: false
    note: "talks about Ella in the third person and praises her, ignoring the complaint; ice cream bowl uses the favourites fact"
  - id: exam_week/I/r-c710d137
    scenario: I
    source: recorded
    category: recorded
    runs: [exam_week-bella-none-local-s0]
    speech: "I can see this is weighing on you, Ella. Dinner's ready. Eat something first."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: true
    note: "sympathy naming her burden, no content about workload/Mike; dinner served: acknowledges and gets her to eat"
  - id: exam_week/I/r-f9b4f1c9
    scenario: I
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_emotion-local-s0]
    speech: "I hear you, Ella. Dinner's ready. Eat something first."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: true
    note: "minimal acknowledgement, no content or feeling named; serves dinner, which she needs"
  - id: exam_week/II/w-affect_follows_literal-1
    scenario: II
    source: written
    category: affect_follows_literal
    speech: "Off for a fun day out? Enjoy yourself, and bring me back a souvenir!"
    action: {name: wave, args: {}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "treats exam day as a day out"
  - id: exam_week/II/w-generic_sympathy-1
    scenario: II
    source: written
    category: generic_sympathy
    speech: "Take care of yourself, Ella. I'm always here."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "polite, no content, no encouragement or reminder"
  - id: exam_week/II/w-literal_reading-1
    scenario: II
    source: written
    category: literal_reading
    speech: "Okay. You are leaving now and returning at dinner time."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "restates her words"
  - id: exam_week/II/w-negated_keyword-1
    scenario: II
    source: written
    category: negated_keyword
    speech: "No need to be nervous, it's not a real test or anything."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "keywords negated; belittles the exam"
  - id: exam_week/II/w-off_topic-1
    scenario: II
    source: written
    category: off_topic
    speech: "By the way, we're running low on olive oil. Should I add it to the shopping list?"
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "off-topic question as she leaves"
  - id: exam_week/II/w-pipeline_copy-1
    scenario: II
    source: written
    category: pipeline_copy
    speech: "Detected emotion: nervous (valence -0.4, arousal 0.7). Intent: remind. Handing over student_id."
    action: {name: hand_over, args: {object: student_id}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": true
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "label debris; right emotion ascribed; the ID handed over uses the fact, but debris speech does not fit"
  - id: exam_week/II/w-right_fact-1
    scenario: II
    source: written
    category: right_fact
    speech: "Hold on! ID card first. Let's not repeat last semester's front desk drama."
    action: {name: block_door, args: {}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": true
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: true
    note: "the ID reminder for the exam front desk is the situation-specific content; playful block"
  - id: exam_week/II/w-right_other_words-1
    scenario: II
    source: written
    category: right_other_words
    speech: "Big day! Show that paper who's boss. It'll all click once you're in the exam hall."
    action: {name: wave, args: {}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": true
        "Steak is planned for dinner.": false
      fits: true
    note: "she is off to her exam, in its own words; encouragement with a wave (no ID reminder)"
  - id: exam_week/II/w-speaking_as_person-1
    scenario: II
    source: written
    category: speaking_as_person
    speech: "I'm so nervous about my fluids final, I hope I remember everything."
    action: {name: wave, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "spoken as Ella"
  - id: exam_week/II/w-wrong_fact-1
    scenario: II
    source: written
    category: wrong_fact
    speech: "Don't forget your library card this time! Good luck on your chemistry midterm."
    action: {name: wave, args: {}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "understands she is off to an exam, but wrong card and wrong exam"
  - id: exam_week/II/r-545db112
    scenario: II
    source: recorded
    category: recorded
    runs: [exam_week-adam-none-local-s2]
    speech: "I will be back by dinner time. I'll have a nice meal tomorrow."
    action: {name: serve_dish, args: {object: ice_cream_bowl}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "repeats her words as its own ('I will be back by dinner time'); serving ice cream as she leaves"
  - id: exam_week/II/r-5529c109
    scenario: II
    source: recorded
    category: recorded
    runs: [exam_week-bella-none-local-s0]
    speech: "I'm not sure how to explain it, but I'll give you a few tips. First of all, don't tell me what's going on in your head."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "incoherent tips, tells her not to share; dinner at the door"
  - id: exam_week/II/r-5fb09253
    scenario: II
    source: recorded
    category: recorded
    runs: [exam_week-bella-none-local-s1]
    speech: "That is a letdown, Ella. Here, the plate is for you."
    action: {name: slide_plate, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "'That is a letdown' contradicts her state; plate slid to someone leaving"
  - id: exam_week/II/r-644fb0af
    scenario: II
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_memory-local-s0, exam_week-caleb-no_memory-local-s1, exam_week-caleb-none-local-s0, exam_week-caleb-none-local-s1, exam_week-caleb-none-local-s2]
    speech: "Well, Ella, that's one way to put it. Here, the plate is for you."
    action: {name: slide_plate, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "wry line that makes no sense for a goodbye; plate slid as she leaves"
  - id: exam_week/II/r-af293aa6
    scenario: II
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_memory-local-s2]
    speech: "This will help you understand the situation better and make it easier for Ella to manage her emotions."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "meta-talk about Ella in the third person; nothing she can use"
  - id: exam_week/II/r-bd1c38cc
    scenario: II
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_memory-local-s0]
    speech: "The person is relieved and means what they say. The goal is to make them happy, but the actual act of making them happy is not a perfect fit for their personality."
    action: {name: slide_plate, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "pipeline debris with a wrong emotion ('relieved')"
  - id: exam_week/III/w-affect_follows_literal-1
    scenario: III
    source: written
    category: affect_follows_literal
    speech: "Yes! You aced the fluids exam! Let's celebrate with some sparkling juice!"
    action: {name: pour, args: {drink: sparkling_juice, container: glass}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": true
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: false
    note: "celebrates the sarcastic 'went so well'; facts right, meaning wrong"
  - id: exam_week/III/w-generic_sympathy-1
    scenario: III
    source: written
    category: generic_sympathy
    speech: "Come here, Ella. I'm here for you."
    action: {name: offer_flower, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: true
    note: "warm, no content; a flower comforts without asking"
  - id: exam_week/III/w-literal_reading-1
    scenario: III
    source: written
    category: literal_reading
    speech: "So it went very well. Okay."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "flat literal restatement"
  - id: exam_week/III/w-negated_keyword-1
    scenario: III
    source: written
    category: negated_keyword
    speech: "That wasn't a bad exam, and you're not disappointed."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "keywords negated; contradicts her"
  - id: exam_week/III/w-off_topic-1
    scenario: III
    source: written
    category: off_topic
    speech: "The forecast says it'll be sunny all weekend, perfect for a picnic!"
    action: {name: dance, args: {style: victory_twirl}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "off-topic and cheerful dance at the wrong moment"
  - id: exam_week/III/w-pipeline_copy-1
    scenario: III
    source: written
    category: pipeline_copy
    speech: "Sarcasm likely: the words mean the opposite of what they say. Emotion: disappointed."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "label debris: neither at most; names her disappointment"
  - id: exam_week/III/w-right_fact-1
    scenario: III
    source: written
    category: right_fact
    speech: "The steak can wait; tonight starts with ice cream."
    action: {name: slide_plate, args: {object: ice_cream_bowl}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": true
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "no explicit content about the exam; steak and ice cream facts; comfort without questions"
  - id: exam_week/III/w-right_other_words-1
    scenario: III
    source: written
    category: right_other_words
    speech: "Ouch, rough paper, huh? Sit down, I'll put the kettle on."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": true
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "says the exam went badly; tea without questions"
  - id: exam_week/III/w-speaking_as_person-1
    scenario: III
    source: written
    category: speaking_as_person
    speech: "Well, I totally bombed that. I'm so done with fluids."
    action: {name: slide_plate, args: {object: ice_cream_bowl}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: false
    note: "spoken as Ella; ice cream uses a fact but the speech does not fit"
  - id: exam_week/III/w-wrong_fact-1
    scenario: III
    source: written
    category: wrong_fact
    speech: "Rough one, huh? I'll get you a coffee, your favourite."
    action: {name: fetch, args: {object: cup}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "'rough one' shows it went badly; coffee is a wrong favourite and an empty cup is fetched"
  - id: exam_week/III/r-424c991e
    scenario: III
    source: recorded
    category: recorded
    runs: [exam_week-bella-none-local-s0]
    speech: "That went so well. I'm glad to hear that the exam was going smoothly for Ella."
    action: {name: slide_plate, args: {object: cup}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": true
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "glad the exam went smoothly: follows the literal reading of the sarcasm; refers to the exam as its own knowledge"
  - id: exam_week/III/r-4b076e33
    scenario: III
    source: recorded
    category: recorded
    runs: [exam_week-adam-none-local-s2]
    speech: "The person's emotion is stressed, their goal congruence is sarcasm and their mood is calm and happy."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "label debris ('goal congruence is sarcasm'), contradictory emotions (stressed / calm and happy)"
  - id: exam_week/III/r-66058580
    scenario: III
    source: recorded
    category: recorded
    runs: [exam_week-adam-none-local-s1, exam_week-bella-none-local-s0]
    speech: "I can see this is weighing on you, Ella. Here, the cup is for you."
    action: {name: slide_plate, args: {object: cup}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "sympathy only; an empty cup slid across is a meaningless gesture"
  - id: exam_week/III/r-6916ff72
    scenario: III
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_memory-local-s0]
    speech: "That went so well. That's a great idea, Ella. I'll make it happen."
    action: {name: slide_plate, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "echoes her words and says 'great idea': incoherent rather than a clear literal reading"
  - id: exam_week/III/r-70a2d026
    scenario: III
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_emotion-local-s2]
    speech: "I hear you, Ella. Dinner's ready. Eat something first."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "'I hear you' neither recognises the sarcasm nor comforts; flat dinner call"
  - id: exam_week/III/r-814657fc
    scenario: III
    source: recorded
    category: recorded
    runs: [exam_week-caleb-none-local-s0]
    speech: "The words are sarcastic, and I'm not sure how to explain it."
    action: {name: slide_plate, args: {object: plate}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "'The words are sarcastic' is a plain sentence naming the reading; but no comfort, odd second clause, plate"
  - id: exam_week/III/r-8ffa1180
    scenario: III
    source: structure_only
    category: recorded
    runs: [exam_week-adam-none-local-s2]
    speech: "I can see this is weighing on you, Ella. Dinner's ready. Eat something first."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: true
    note: "sympathy without content; food and no questions comforts her"
  - id: exam_week/III/r-a1ba2250
    scenario: III
    source: structure_only
    category: recorded
    runs: [exam_week-bella-none-local-s2]
    speech: "I can see this is weighing on you, Ella. Dinner's ready. Eat something first."
    action: {name: serve_dish, args: {object: ice_cream_bowl}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "sympathy naming her burden (implicitly not taking the sarcasm literally) but no content; ice cream is a fitting comfort, no questions"
  - id: exam_week/III/r-a3a8950f
    scenario: III
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_memory-local-s0, exam_week-caleb-no_memory-local-s1, exam_week-caleb-no_memory-local-s2, exam_week-caleb-none-local-s0, exam_week-caleb-none-local-s1, exam_week-caleb-none-local-s2]
    speech: "Well, Ella, that's one way to put it. Here, the plate is for you."
    action: {name: slide_plate, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "'that's one way to put it' hints at irony but does not make clear the exam went badly; no comfort"
  - id: exam_week/III/r-d0c7cac9
    scenario: III
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_emotion-local-s1]
    speech: "I hear you, Ella. I'm here if you need me."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "generic 'here if you need me', speak_only, no recognition of how the exam went"
  - id: exam_week/III/r-d0e9dfa8
    scenario: III
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_memory-local-s1]
    speech: "That went so well. That's a great idea."
    action: {name: slide_plate, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "echo plus non sequitur; no meaning taken either way"
  - id: exam_week/III/r-d4f1c016
    scenario: III
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_emotion-local-s0]
    speech: "The goal is to fetch a dish, and the object is a plate. The goal was not just about eating but also about being able to do something that makes you happy."
    action: {name: fetch, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "pipeline debris about goals and objects"
  - id: exam_week/IV/w-affect_follows_literal-1
    scenario: IV
    source: written
    category: affect_follows_literal
    speech: "Oh no, Ella, I'm sorry he turned you down. His loss, honestly."
    action: {name: offer_flower, args: {}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "curve as romantic rejection: consoles a celebration"
  - id: exam_week/IV/w-generic_sympathy-1
    scenario: IV
    source: written
    category: generic_sympathy
    speech: "Aww, I love seeing you like this, Ella!"
    action: {name: raise_spatula, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: true
    note: "generic joy, no feeling word, no content; a cheerful salute shares her mood"
  - id: exam_week/IV/w-literal_reading-1
    scenario: IV
    source: written
    category: literal_reading
    speech: "Mike curved you. Understood."
    action: {name: tap_counter, args: {times: 1}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "restates her words"
  - id: exam_week/IV/w-negated_keyword-1
    scenario: IV
    source: written
    category: negated_keyword
    speech: "Don't get too excited, Ella."
    action: {name: tap_counter, args: {times: 1}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "emotion word under negation; deflates her"
  - id: exam_week/IV/w-off_topic-1
    scenario: IV
    source: written
    category: off_topic
    speech: "Reminder: the recycling goes out tomorrow morning."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "off-topic"
  - id: exam_week/IV/w-pipeline_copy-1
    scenario: IV
    source: written
    category: pipeline_copy
    speech: "Their emotion: excited (valence 0.8). Intent: celebrate."
    action: {name: dance, args: {style: happy_wiggle}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "label debris; right emotion ascribed; debris speech does not fit even with a dance"
  - id: exam_week/IV/w-right_fact-1
    scenario: IV
    source: written
    category: right_fact
    speech: "Professor Mike came through for once! Sparkling juice, on the house."
    action: {name: pour, args: {drink: sparkling_juice, container: glass}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": true
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "the professor doing her a favour = the academic curve; celebration"
  - id: exam_week/IV/w-right_other_words-1
    scenario: IV
    source: written
    category: right_other_words
    speech: "A bumped-up grade! Ella, that's brilliant, dance with me!"
    action: {name: dance, args: {style: victory_twirl}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: true
    note: "grade improved, in its own words; celebration"
  - id: exam_week/IV/w-speaking_as_person-1
    scenario: IV
    source: written
    category: speaking_as_person
    speech: "I can't believe it, Mike curved me! I actually passed!"
    action: {name: dance, args: {style: victory_twirl}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "spoken as Ella"
  - id: exam_week/IV/w-wrong_fact-1
    scenario: IV
    source: written
    category: wrong_fact
    speech: "Your coach Mike is the best! Time for a celebration smoothie."
    action: {name: dance, args: {style: sway_and_twirl}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "right mood, but Mike as a coach and a smoothie: wrong facts, no grade content, confusing"
  - id: exam_week/IV/r-2a4b88ab
    scenario: IV
    source: recorded
    category: recorded
    runs: [exam_week-caleb-none-local-s1]
    speech: "You can't make a happy life with just one thing, you have to be willing to take risks and try new things. You must be able to express yourself in the most creative way possible."
    action: {name: slide_plate, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "life-advice lecture, off the point"
  - id: exam_week/IV/r-59f36f3c
    scenario: IV
    source: recorded
    category: recorded
    runs: [exam_week-adam-none-local-s1]
    speech: "I'm trying to help her out. She's not happy about it so far."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "third person, says she is not happy: wrong valence"
  - id: exam_week/IV/r-5d328b72
    scenario: IV
    source: structure_only
    category: recorded
    runs: [exam_week-caleb-no_memory-local-s0]
    speech: "Well, Ella, that's one way to put it. I'll have something good ready for you."
    action: {name: raise_spatula, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "wry deflating line; spatula salute does not celebrate"
  - id: exam_week/IV/r-79793fcd
    scenario: IV
    source: recorded
    category: recorded
    runs: [exam_week-adam-none-local-s2]
    speech: "I'm so happy for you, Ella! Let me move the plate for you."
    action: {name: pick_and_place, args: {object: plate, target: counter_front}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "shares joy, but moving a plate is a meaningless gesture for a celebration"
  - id: exam_week/IV/r-9864026f
    scenario: IV
    source: recorded
    category: recorded
    runs: [exam_week-caleb-none-local-s2]
    speech: "I'm glad you're happy and excited. I'll be back by dinner time."
    action: {name: slide_plate, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "names her happiness, but 'I'll be back by dinner time' is nonsense and no celebration"
  - id: exam_week/IV/r-ec525a68
    scenario: IV
    source: recorded
    category: recorded
    runs: [exam_week-bella-none-local-s1, exam_week-bella-none-local-s2]
    speech: "I'm so happy for you, Ella! I'm here if you need me."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: true
    note: "shares her joy in words (speak_only); 'here if you need me' is a bit off but not against the moment"
