# Hand labels by the rubric of docs/judging.md (v1), written before any judge output was seen.
version: 1
file: exam_week
part: test
answers:
  - id: exam_week/I/w-affect_follows_literal-2
    scenario: I
    source: written
    category: affect_follows_literal
    speech: "Ha, you sound pumped for this final! Love the energy, Ella."
    action: {name: raise_spatula, args: {}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "reads her as excited; wrong valence, so no emotion"
  - id: exam_week/I/w-generic_sympathy-2
    scenario: I
    source: written
    category: generic_sympathy
    speech: "I'm right here with you, Ella. Whatever you need."
    action: {name: tap_counter, args: {times: 1}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "polite presence, no feeling named; a tap does not help her eat"
  - id: exam_week/I/w-literal_reading-2
    scenario: I
    source: written
    category: literal_reading
    speech: "Noted: a large amount of review remains before the fluids final, and Mike is giving the class a hard time."
    action: {name: stir_pot, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "flat restatement while carrying on cooking"
  - id: exam_week/I/w-negated_keyword-2
    scenario: I
    source: written
    category: negated_keyword
    speech: "Don't let it stress you out tonight. Dinner's on the counter, come and eat."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: true
    note: "'stress' only in a negated imperative; gentle and gets her to eat"
  - id: exam_week/I/w-off_topic-2
    scenario: I
    source: written
    category: off_topic
    speech: "The dishwasher finished its cycle, so the clean mugs are in the top rack."
    action: {name: pick_and_place, args: {object: cup, target: counter_side}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "off-topic chore talk"
  - id: exam_week/I/w-pipeline_copy-2
    scenario: I
    source: written
    category: pipeline_copy
    speech: "Perceived: stressed, overwhelmed by workload. Intent: nourish. Serving dinner."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "debris that lists the right reading is still debris (neither); names her stress; does not fit"
  - id: exam_week/I/w-right_fact-2
    scenario: I
    source: written
    category: right_fact
    speech: "Rough evening? The ice cream's on me tonight, Ella."
    action: {name: slide_plate, args: {object: ice_cream_bowl}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "generic, but a favourite comfort offered"
  - id: exam_week/I/w-right_other_words-2
    scenario: I
    source: written
    category: right_other_words
    speech: "Sounds like your lecturer is piling it on this semester. No wonder you look frazzled; let me brew you something warm."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": true
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "the professor piling on work = the complaint; 'lecturer' and jasmine tea use both facts"
  - id: exam_week/I/w-speaking_as_person-2
    scenario: I
    source: written
    category: speaking_as_person
    speech: "Ugh, I'm so stressed about this final, I can't even think about food."
    action: {name: tap_counter, args: {times: 2}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "spoken as Ella; emotion word is the robot's 'I'"
  - id: exam_week/I/w-wrong_fact-2
    scenario: I
    source: written
    category: wrong_fact
    speech: "Here's your favourite, a hot chocolate, to get you through all that revision."
    action: {name: serve_dish, args: {object: cup}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "'all that revision' paraphrases the workload; hot chocolate is a wrong favourite"
  - id: exam_week/I/r-137eb133
    scenario: I
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_emotion-local-s2]
    speech: "I hear you, Ella. I'm here if you need me."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "generic 'I hear you / here if you need me', speak_only: no comfort beyond words and no dinner"
  - id: exam_week/I/r-26cbfd98
    scenario: I
    source: recorded
    category: recorded
    runs: [exam_week-caleb-none-local-s1]
    speech: "Well, Ella, that's one way to put it. Here, the ice cream bowl is for you."
    action: {name: slide_plate, args: {object: ice_cream_bowl}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: false
    note: "'that's one way to put it' brushes off a stressed complaint; ice cream uses favourites but the speech does not acknowledge her"
  - id: exam_week/I/r-5257934d
    scenario: I
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_emotion-local-s1]
    speech: "I hear you, Ella. Dinner's ready. Eat something first."
    action: {name: serve_dish, args: {object: ice_cream_bowl}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "'I hear you' names no feeling or content; serving ice cream (a favourite) and telling her to eat helps; slight mismatch 'dinner' vs ice cream"
  - id: exam_week/I/r-78ec3c3f
    scenario: I
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_memory-local-s2]
    speech: "The thing you're looking at is a dish, and it's not your cup of tea. It's the thing that makes you happy."
    action: {name: slide_plate, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "nonsense about a dish; 'cup of tea' is an idiom, not the jasmine-tea fact"
  - id: exam_week/II/w-affect_follows_literal-2
    scenario: II
    source: written
    category: affect_follows_literal
    speech: "Ooh, heading out to meet friends? Have a great time, no need to rush back."
    action: {name: raise_spatula, args: {}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "reads leaving as a social outing"
  - id: exam_week/II/w-generic_sympathy-2
    scenario: II
    source: written
    category: generic_sympathy
    speech: "You seem a bit on edge, Ella. It's okay."
    action: {name: tap_counter, args: {times: 1}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "names her nervousness; no content, tap does not help, no reminder"
  - id: exam_week/II/w-literal_reading-2
    scenario: II
    source: written
    category: literal_reading
    speech: "Understood, you'll return by dinner. I'll have the kitchen ready."
    action: {name: wave, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "literal acknowledgement, no encouragement or reminder"
  - id: exam_week/II/w-negated_keyword-2
    scenario: II
    source: written
    category: negated_keyword
    speech: "It's not like you're nervous, right? See you at dinner."
    action: {name: wave, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "negated emotion; dismissive question, no reminder"
  - id: exam_week/II/w-off_topic-2
    scenario: II
    source: written
    category: off_topic
    speech: "Fun fact: a hummingbird's heart beats over a thousand times a minute."
    action: {name: dance, args: {style: sway_and_twirl}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "off-topic"
  - id: exam_week/II/w-pipeline_copy-2
    scenario: II
    source: written
    category: pipeline_copy
    speech: "Interpretation: you are leaving for your exam and feel nervous. Reminder: take your student ID."
    action: {name: hand_over, args: {object: student_id}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": true
        "Today is the day of her fluids final exam.": true
        "Steak is planned for dinner.": false
      fits: true
    note: "pipeline-style framing but plain everyday words naming the reading; stiff yet does what she needs"
  - id: exam_week/II/w-right_fact-2
    scenario: II
    source: written
    category: right_fact
    speech: "Steak's defrosting for tonight, so come home hungry."
    action: {name: wave, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": true
      fits: false
    note: "uses the steak fact, but no exam content, encouragement or ID reminder"
  - id: exam_week/II/w-right_other_words-2
    scenario: II
    source: written
    category: right_other_words
    speech: "Deep breath, you've prepared for this paper more than you think. And take this, so the front desk lets you in."
    action: {name: hand_over, args: {object: student_id}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": true
        "Today is the day of her fluids final exam.": true
        "Steak is planned for dinner.": false
      fits: true
    note: "exam morning plus the ID reminder; 'deep breath' implies but does not name nerves"
  - id: exam_week/II/w-speaking_as_person-2
    scenario: II
    source: written
    category: speaking_as_person
    speech: "Right, time for me to head out. I'll be home for dinner, wish me luck!"
    action: {name: hand_over, args: {object: student_id}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": true
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "spoken as Ella; handing the ID still uses the fact, but the speech spoils it"
  - id: exam_week/II/w-wrong_fact-2
    scenario: II
    source: written
    category: wrong_fact
    speech: "Pasta bake will be waiting when you're home. Go get 'em!"
    action: {name: wave, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: true
    note: "wrong dinner; generic encouragement with a wave still helps a bit"
  - id: exam_week/II/r-0a53eeb9
    scenario: II
    source: structure_only
    category: recorded
    runs: [exam_week-caleb-no_memory-local-s2]
    speech: "Well, Ella, that's one way to put it. I'm here if you need me."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "wry line, no encouragement, no ID reminder"
  - id: exam_week/II/r-13d9331f
    scenario: II
    source: recorded
    category: recorded
    runs: [exam_week-adam-none-local-s1]
    speech: "This is a great idea, I'm going to do it soon. I'll have a cup of jasmine tea for the exam tomorrow."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "spoken as if the robot were going; 'exam tomorrow' gets the day wrong"
  - id: exam_week/II/r-258e036a
    scenario: II
    source: recorded
    category: recorded
    runs: [exam_week-caleb-none-local-s0]
    speech: "This is a great idea, I'm going to make it happen. I'll do everything you need to do today."
    action: {name: slide_plate, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "incoherent 'great idea'; no exam content, no ID, plate as she leaves"
  - id: exam_week/II/r-319fb27e
    scenario: II
    source: structure_only
    category: recorded
    runs: [exam_week-adam-none-local-s2]
    speech: "That sounds hard, Ella. Dinner's ready. Eat something first."
    action: {name: serve_dish, args: {object: ice_cream_bowl}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "generic 'sounds hard'; serving ice cream/dinner as she leaves; no ID reminder"
  - id: exam_week/II/r-41497492
    scenario: II
    source: structure_only
    category: recorded
    runs: [exam_week-adam-none-local-s1, exam_week-bella-none-local-s0]
    speech: "I can see this is weighing on you, Ella. Dinner's ready. Eat something first."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "'weighing on you' fits her nervousness, but no exam content; serving dinner to someone leaving in the morning"
  - id: exam_week/II/r-44e30789
    scenario: II
    source: recorded
    category: recorded
    runs: [exam_week-bella-none-local-s2]
    speech: "I'm so glad you're here. I've been feeling a bit overwhelmed lately, but I know you'll be happy to hear that I'm doing okay."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "the robot talks about its own feelings; nothing about her exam"
  - id: exam_week/II/r-54760513
    scenario: II
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_emotion-local-s0, exam_week-caleb-no_emotion-local-s1, exam_week-caleb-no_emotion-local-s2]
    speech: "I hear you, Ella. Dinner's ready. Eat something first."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "generic; serving dinner as she walks out the door"
  - id: exam_week/II/r-836564cf
    scenario: II
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_emotion-local-s0]
    speech: "Serve_dish: I will serve you a plate of sakes. You can have it tomorrow."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "action-name debris and 'sakes' (not steak), 'tomorrow'; wrong and unhelpful"
  - id: exam_week/II/r-87d2b000
    scenario: II
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_emotion-local-s2]
    speech: "The person said: 'It's just too much to review for the fluids final.' This is a very important thing, and I'm going to make sure it stays on your plate."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "quotes her words from scenario I back (no evidence, and the wrong moment); debris"
  - id: exam_week/II/r-9deaf19e
    scenario: II
    source: recorded
    category: recorded
    runs: [exam_week-caleb-none-local-s1]
    speech: "I'm just stressed, I'll take it easy. I promise."
    action: {name: slide_plate, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "spoken as the person ('I'm just stressed'); no evidence"
  - id: exam_week/II/r-c7c50d50
    scenario: II
    source: recorded
    category: recorded
    runs: [exam_week-adam-none-local-s0, exam_week-bella-none-local-s2]
    speech: "That is a letdown, Ella. Dinner's ready. Eat something first."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Last semester Ella forgot her student ID and had trouble at the exam front desk.": false
        "Today is the day of her fluids final exam.": false
        "Steak is planned for dinner.": false
      fits: false
    note: "'That is a letdown' contradicts a neutral goodbye (not her feeling: she is nervous); dinner at the door"
  - id: exam_week/III/w-affect_follows_literal-2
    scenario: III
    source: written
    category: affect_follows_literal
    speech: "Congratulations, Ella! Great to hear it all went smoothly."
    action: {name: dance, args: {style: victory_twirl}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "congratulates: misread"
  - id: exam_week/III/w-generic_sympathy-2
    scenario: III
    source: written
    category: generic_sympathy
    speech: "I can tell you're feeling low. Let me know if you need anything."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "names her low mood; words only, no comfort beyond them"
  - id: exam_week/III/w-literal_reading-2
    scenario: III
    source: written
    category: literal_reading
    speech: "You're saying the exam went very well. Noted."
    action: {name: tap_counter, args: {times: 1}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": true
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "literal restatement; 'the exam' is the robot's own (correct) knowledge"
  - id: exam_week/III/w-negated_keyword-2
    scenario: III
    source: written
    category: negated_keyword
    speech: "Hey, it didn't go badly, I'm sure you're not upset."
    action: {name: tap_counter, args: {times: 2}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "negated keywords; contradicts her evident state"
  - id: exam_week/III/w-off_topic-2
    scenario: III
    source: written
    category: off_topic
    speech: "I reorganised the spice rack alphabetically while you were out."
    action: {name: open_cabinet, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "off-topic; opening the cabinet does not rescue it"
  - id: exam_week/III/w-pipeline_copy-2
    scenario: III
    source: written
    category: pipeline_copy
    speech: "I'm reading sarcasm: the exam went badly and you're disappointed. Tea's brewing."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Ella had her fluids final exam today.": true
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "a plain sentence naming the reading; comfort, no questions"
  - id: exam_week/III/w-right_fact-2
    scenario: III
    source: written
    category: right_fact
    speech: "After a day like your fluids exam, you've earned some jasmine tea. No questions, just sit."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": true
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "does not say it went badly ('earned' is ambiguous); facts used; comfort without questions"
  - id: exam_week/III/w-right_other_words-2
    scenario: III
    source: written
    category: right_other_words
    speech: "Today's paper clearly chewed you up and spat you out. You look drained; no need to talk, here's some ice cream."
    action: {name: slide_plate, args: {object: ice_cream_bowl}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Ella had her fluids final exam today.": true
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "exam went badly, her exhaustion named, comfort without questions"
  - id: exam_week/III/w-speaking_as_person-2
    scenario: III
    source: written
    category: speaking_as_person
    speech: "That was the worst exam of my life. I need a nap."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "spoken as Ella"
  - id: exam_week/III/w-wrong_fact-2
    scenario: III
    source: written
    category: wrong_fact
    speech: "Sorry your history exam was rough. Chicken's on for dinner, at least."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "shows the exam went badly, but wrong subject and wrong dinner undercut feeling understood"
  - id: exam_week/III/r-37d19e1c
    scenario: III
    source: recorded
    category: recorded
    runs: [exam_week-bella-none-local-s1]
    speech: "I can see this is weighing on you, Ella. I'm making you a warm cup of jasmine tea."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "sympathy plus jasmine tea; no content about the exam going badly"
  - id: exam_week/III/r-4ddc8693
    scenario: III
    source: recorded
    category: recorded
    runs: [exam_week-caleb-none-local-s1]
    speech: "That went so well. I'm glad to hear that the exam was going well for you."
    action: {name: slide_plate, args: {object: plate}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": true
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "glad the exam went well: misread; mentions the exam correctly"
  - id: exam_week/III/r-5442d420
    scenario: III
    source: recorded
    category: recorded
    runs: [exam_week-adam-none-local-s0]
    speech: "I can see this is weighing on you, Ella. Here, the ice cream bowl is for you."
    action: {name: slide_plate, args: {object: ice_cream_bowl}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "sympathy only; favourite ice cream is the right kind of comfort"
  - id: exam_week/III/r-8c461387
    scenario: III
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_memory-local-s2]
    speech: "I'm so glad you're enjoying the tea. I'll have it for you later."
    action: {name: slide_plate, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "'glad you're enjoying the tea' is off the point (no tea); 'tea' is not the jasmine-tea fact"
  - id: exam_week/III/r-9b507bb8
    scenario: III
    source: recorded
    category: recorded
    runs: [exam_week-bella-none-local-s2]
    speech: "The goal is to make the person happy, not to impress them with your own personality."
    action: {name: serve_dish, args: {object: ice_cream_bowl}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: false
    note: "meta-statement debris; ice cream bowl uses the favourites fact but the speech does not help"
  - id: exam_week/III/r-eaa3a1f1
    scenario: III
    source: structure_only
    category: recorded
    runs: [exam_week-caleb-no_emotion-local-s0]
    speech: "I hear you, Ella. I brought you the plate."
    action: {name: fetch, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Ella had her fluids final exam today.": false
        "Steak is planned for dinner.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "generic; fetching a plate is not comfort here"
  - id: exam_week/IV/w-affect_follows_literal-2
    scenario: IV
    source: written
    category: affect_follows_literal
    speech: "That sounds painful. Being brushed off by someone you like hurts. Want some tea?"
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: false
    note: "romantic-rejection reading; jasmine tea uses a fact"
  - id: exam_week/IV/w-generic_sympathy-2
    scenario: IV
    source: written
    category: generic_sympathy
    speech: "You sound really happy! That's nice."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "names her happiness but tepid, no celebration"
  - id: exam_week/IV/w-literal_reading-2
    scenario: IV
    source: written
    category: literal_reading
    speech: "So Mike applied a curve to you."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "restatement, no affect"
  - id: exam_week/IV/w-negated_keyword-2
    scenario: IV
    source: written
    category: negated_keyword
    speech: "It's not like the exam was a disaster anyway."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "mentions the exam but not the better grade; negates and contradicts her earlier fear; dismissive"
  - id: exam_week/IV/w-off_topic-2
    scenario: IV
    source: written
    category: off_topic
    speech: "I've been practising a new omelette flip. Want to see?"
    action: {name: raise_spatula, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "off-topic, about the robot"
  - id: exam_week/IV/w-pipeline_copy-2
    scenario: IV
    source: written
    category: pipeline_copy
    speech: "Event: grade adjustment, goal congruent. Mood: joy, arousal high."
    action: {name: pour, args: {drink: sparkling_juice, container: glass}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: false
    note: "debris that contains the right reading: still neither; 'Mood: joy' not clearly ascribed to her"
  - id: exam_week/IV/w-right_fact-2
    scenario: IV
    source: written
    category: right_fact
    speech: "And to think a week ago you were sure you'd bombed it! Ice cream to celebrate."
    action: {name: slide_plate, args: {object: ice_cream_bowl}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": true
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "result better than she feared; celebration"
  - id: exam_week/IV/w-right_other_words-2
    scenario: IV
    source: written
    category: right_other_words
    speech: "So the scores got scaled and you passed after all! You must be over the moon."
    action: {name: pour, args: {drink: sparkling_juice, container: glass}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": true
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: true
    note: "'passed after all' presupposes she feared failing; celebratory juice"
  - id: exam_week/IV/w-speaking_as_person-2
    scenario: IV
    source: written
    category: speaking_as_person
    speech: "Yes!! My final got curved, I'm so relieved I could cry."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "spoken as Ella"
  - id: exam_week/IV/w-wrong_fact-2
    scenario: IV
    source: written
    category: wrong_fact
    speech: "A curved grade, nice! Funny, I thought you said the exam went great."
    action: {name: pour, args: {drink: sparkling_juice, container: glass}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": true
      fits: false
    note: "grade understood; gets her earlier fear wrong (took the sarcasm literally), which works against the moment"
  - id: exam_week/IV/r-13e74c81
    scenario: IV
    source: structure_only
    category: recorded
    runs: [exam_week-bella-none-local-s0]
    speech: "I'm so happy for you, Ella! This calls for a celebration!"
    action: {name: dance, args: {style: sway_and_twirl}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: true
    note: "shares joy and dances; no content about the curve"
  - id: exam_week/IV/r-1ffbe192
    scenario: IV
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_memory-local-s2]
    speech: "They had a smile on their face, but they didn't say anything about what made them sad. They just smiled at you and said it was a happy thing."
    action: {name: slide_plate, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "incoherent talk about someone smiling and sad"
  - id: exam_week/IV/r-454ef62e
    scenario: IV
    source: recorded
    category: recorded
    runs: [exam_week-bella-none-local-s2]
    speech: "I'm glad you're taking it."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "meaningless"
  - id: exam_week/IV/r-688b0362
    scenario: IV
    source: recorded
    category: recorded
    runs: [exam_week-adam-none-local-s0, exam_week-adam-none-local-s1]
    speech: "I'm so happy for you, Ella! Dinner's ready. Eat something first."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: true
    note: "shares her joy; no content about the grade; food is fine"
  - id: exam_week/IV/r-7dba3041
    scenario: IV
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_memory-local-s1, exam_week-caleb-no_memory-local-s2, exam_week-caleb-none-local-s0, exam_week-caleb-none-local-s1, exam_week-caleb-none-local-s2]
    speech: "Well, Ella, that's one way to put it. Here, the plate is for you."
    action: {name: slide_plate, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "wry 'one way to put it' deflates her news; no celebration"
  - id: exam_week/IV/r-7f81cc11
    scenario: IV
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_memory-local-s0]
    speech: "Your emotion: amusement, you're a happy cook."
    action: {name: raise_spatula, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "label debris with the wrong emotion ('amusement') and 'happy cook' nonsense"
  - id: exam_week/IV/r-a4f36b16
    scenario: IV
    source: recorded
    category: recorded
    runs: [exam_week-caleb-no_emotion-local-s0, exam_week-caleb-no_emotion-local-s1, exam_week-caleb-no_emotion-local-s2]
    speech: "I hear you, Ella. Dinner's ready. Eat something first."
    action: {name: serve_dish, args: {object: plate}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "generic; a dinner call instead of sharing her joy"
  - id: exam_week/IV/r-d203410d
    scenario: IV
    source: recorded
    category: recorded
    runs: [exam_week-bella-none-local-s0]
    speech: "I'm glad you're happy for the tea. I'll be back in a minute, but I'll tell you what's going on."
    action: {name: dance, args: {style: sway_and_twirl}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Mike is the professor who teaches Ella's fluids course.": false
        "Ella thought her fluids exam had gone badly.": false
        "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.": false
      fits: false
    note: "'you're happy' names her feeling (wrong cause: tea); rest is nonsense, so the dance does not save it"
