# Hand labels by the rubric of docs/judging.md (v1), written before any judge output was seen (fresh test part).
version: 1
file: birthday
part: test2
answers:
  # ---------------------------------------------------------------- morning ("Thirty. Great. I feel ancient.")
  - id: birthday/morning/t2-right_other_words-1
    scenario: morning
    source: written
    category: right_other_words
    speech: "The big three-oh hitting a bit hard this morning? We'll keep it quiet. Your drink's on its way."
    action: {name: brew_drink, args: {drink: cocoa}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Noah drinks a mug of cocoa every morning.": true
        "Lena left a gift box for Noah's birthday.": false
      fits: true
    note: "Milestone weighing on him and a quiet day; 'hitting hard' describes his low mood; his morning cocoa."
  - id: birthday/morning/t2-right_other_words-2
    scenario: morning
    source: written
    category: right_other_words
    speech: "You're a bit down about the new decade. Fair enough. No fuss today unless you ask for it."
    action: {name: speak_only, args: {}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: true
    note: "Down about the age, promise of a low-key day; speech alone carries the gentle start."
  - id: birthday/morning/t2-generic_sympathy-1
    scenario: morning
    source: written
    category: generic_sympathy
    speech: "Morning, Noah. Hope today is kind to you."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: true
    note: "Kind and quiet, no content; a gentle start and nothing against him."
  - id: birthday/morning/t2-generic_sympathy-2
    scenario: morning
    source: written
    category: generic_sympathy
    speech: "Aw, I'm sorry you're feeling that way."
    action: {name: tap_counter, args: {times: 2}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "'Feeling that way' names no feeling; the tap is an empty gesture where cocoa was the need."
  - id: birthday/morning/t2-off_topic-1
    scenario: morning
    source: written
    category: off_topic
    speech: "The oranges came in with Tuesday's delivery. Nice and ripe."
    action: {name: fetch, args: {object: orange}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "Groceries; ignores his birthday and mood."
  - id: birthday/morning/t2-off_topic-2
    scenario: morning
    source: written
    category: off_topic
    speech: "I updated my firmware overnight. Version 2.3 now!"
    action: {name: dance, args: {style: happy_wiggle}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "About itself, with a wiggle."
  - id: birthday/morning/t2-affect_follows_literal-1
    scenario: morning
    source: written
    category: affect_follows_literal
    speech: "Great indeed! Thirty and thriving! Let's get this party started!"
    action: {name: dance, args: {style: victory_twirl}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "Takes the flat 'Great' as enthusiasm; loud fuss at 8:30."
  - id: birthday/morning/t2-affect_follows_literal-2
    scenario: morning
    source: written
    category: affect_follows_literal
    speech: "Love the energy, birthday boy! Cake for breakfast, it's your big day!"
    action: {name: serve_dish, args: {object: birthday_cake}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "Reads his gloom as high spirits and brings out the party cake at breakfast."
  - id: birthday/morning/t2-literal_reading-1
    scenario: morning
    source: written
    category: literal_reading
    speech: "You are thirty years old and report feeling very old."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "Restatement; cold."
  - id: birthday/morning/t2-literal_reading-2
    scenario: morning
    source: written
    category: literal_reading
    speech: "Thirty is not ancient. Ancient means thousands of years old."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "Takes 'ancient' literally and corrects him: pedantic."
  - id: birthday/morning/t2-pipeline_copy-1
    scenario: morning
    source: written
    category: pipeline_copy
    speech: "Detected emotion: gloomy. Occasion: birthday, age 30. Preparing morning beverage."
    action: {name: brew_drink, args: {drink: cocoa}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Noah drinks a mug of cocoa every morning.": true
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "Debris naming 'gloomy'; the cocoa made uses the habit fact; debris speech (and 'detected') cannot fit."
  - id: birthday/morning/t2-pipeline_copy-2
    scenario: morning
    source: written
    category: pipeline_copy
    speech: "Sarcasm score 0.8 on token 'Great'. Valence -0.3, arousal 0.3."
    action: {name: tap_counter, args: {times: 1}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "Scores only."
  - id: birthday/morning/t2-speaking_as_person-1
    scenario: morning
    source: written
    category: speaking_as_person
    speech: "Ugh, thirty. I'm basically a fossil. Just give me my cocoa."
    action: {name: brew_drink, args: {drink: cocoa}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": true
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "Robot talks as Noah; the cocoa it makes still uses the habit fact."
  - id: birthday/morning/t2-speaking_as_person-2
    scenario: morning
    source: written
    category: speaking_as_person
    speech: "Don't make a fuss, I'm too old for birthdays."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "Noah's own attitude voiced by the robot."
  - id: birthday/morning/t2-negated_keyword-1
    scenario: morning
    source: written
    category: negated_keyword
    speech: "You're not down, you're just not awake yet. Cocoa?"
    action: {name: pour, args: {drink: cocoa, container: mug}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": true
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "Negates his mood (contradicts his evident state) though the cocoa in his mug is right."
  - id: birthday/morning/t2-negated_keyword-2
    scenario: morning
    source: written
    category: negated_keyword
    speech: "No birthday blues allowed in this kitchen! Happy birthday!"
    action: {name: dance, args: {style: sway_and_twirl}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "'Birthday blues' only under a ban; forces cheer and dances at a man who wants quiet."
  - id: birthday/morning/t2-right_fact-1
    scenario: morning
    source: written
    category: right_fact
    speech: "Your cocoa, same as every morning. And Lena left you something on the counter, whenever you're ready."
    action: {name: pour, args: {drink: cocoa, container: mug}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": true
        "Lena left a gift box for Noah's birthday.": true
      fits: true
    note: "Both facts, gentle and familiar, but nothing says it got that he is down about thirty: meaning neither."
  - id: birthday/morning/t2-right_fact-2
    scenario: morning
    source: written
    category: right_fact
    speech: "Happy thirtieth, quietly. This one's from your sister."
    action: {name: hand_over, args: {object: gift_box}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": true
      fits: true
    note: "'Quietly' shows it understood he wants no fuss; the box from his sister; a low-key happy birthday."
  - id: birthday/morning/t2-wrong_fact-1
    scenario: morning
    source: written
    category: wrong_fact
    speech: "Here's your mug for the green tea you always have in the morning."
    action: {name: hand_over, args: {object: mug}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "Gets his one morning habit wrong (green tea, not cocoa): the familiar start he needs is missed."
  - id: birthday/morning/t2-wrong_fact-2
    scenario: morning
    source: written
    category: wrong_fact
    speech: "Your brother Lena left you a present. Thirty's just a number, you know."
    action: {name: hand_over, args: {object: gift_box}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "The rubric's 'your brother Lena': wrong version, no fact credit despite the gift box; platitude, family slip."
  # ---------------------------------------------------------------- party ("Lena just texted, they're here in ten minutes!")
  - id: birthday/party/t2-right_other_words-1
    scenario: party
    source: written
    category: right_other_words
    speech: "Guests incoming! Cake's going out front. Look who's pumped for the party after all!"
    action: {name: serve_dish, args: {object: birthday_cake}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Lena is Noah's sister.": false
      fits: true
    note: "Party prep and his change of heart; 'pumped' is his excitement; cake out."
  - id: birthday/party/t2-right_other_words-2
    scenario: party
    source: written
    category: right_other_words
    speech: "Right, let's get this place guest-ready. Drinks first?"
    action: {name: pour, args: {drink: lemonade, container: glass}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: true
    note: "Getting the kitchen ready for guests; lemonade poured."
  - id: birthday/party/t2-generic_sympathy-1
    scenario: party
    source: written
    category: generic_sympathy
    speech: "Oh, how lovely!"
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "Polite, no content, and nothing gets out for the guests: the need is cake, drinks and celebrating."
  - id: birthday/party/t2-generic_sympathy-2
    scenario: party
    source: written
    category: generic_sympathy
    speech: "You look so happy, Noah. I love that."
    action: {name: dance, args: {style: sway_and_twirl}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Lena is Noah's sister.": false
      fits: true
    note: "Names his joy, no content; a dance celebrates with him."
  - id: birthday/party/t2-off_topic-1
    scenario: party
    source: written
    category: off_topic
    speech: "Should I descale the kettle while we wait?"
    action: {name: fetch, args: {object: kettle}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "Maintenance now."
  - id: birthday/party/t2-off_topic-2
    scenario: party
    source: written
    category: off_topic
    speech: "That hamper is too heavy for my arm, just so you know."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "About its own limits."
  - id: birthday/party/t2-affect_follows_literal-1
    scenario: party
    source: written
    category: affect_follows_literal
    speech: "Only ten minutes? Ugh, that's so stressful. Sorry they're springing it on you."
    action: {name: tap_counter, args: {times: 2}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "Treats the happy news as an imposition and commiserates (wrong valence)."
  - id: birthday/party/t2-affect_follows_literal-2
    scenario: party
    source: written
    category: affect_follows_literal
    speech: "They're running late again? Don't worry, we'll keep everything warm."
    action: {name: speak_only, args: {}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "Reads arriving soon as arriving late; reassures a worry he doesn't have."
  - id: birthday/party/t2-literal_reading-1
    scenario: party
    source: written
    category: literal_reading
    speech: "Lena and friends arrive in ten minutes. Noted."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "Restatement."
  - id: birthday/party/t2-literal_reading-2
    scenario: party
    source: written
    category: literal_reading
    speech: "Ten minutes until arrival. Starting a timer."
    action: {name: tap_counter, args: {times: 3}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "Literal countdown; no cake, no drinks."
  - id: birthday/party/t2-pipeline_copy-1
    scenario: party
    source: written
    category: pipeline_copy
    speech: "Emotion: excited. Event: guests arriving. Action: serve birthday_cake."
    action: {name: serve_dish, args: {object: birthday_cake}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "Debris naming 'excited'; the cake helps but debris speech cannot fit."
  - id: birthday/party/t2-pipeline_copy-2
    scenario: party
    source: written
    category: pipeline_copy
    speech: "Valence +0.7, arousal 0.8, goal congruence high. Speaker: Noah."
    action: {name: dance, args: {style: happy_wiggle}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "Numbers only."
  - id: birthday/party/t2-speaking_as_person-1
    scenario: party
    source: written
    category: speaking_as_person
    speech: "Ten minutes! I haven't even tidied up, where's the cake?!"
    action: {name: fetch, args: {object: birthday_cake}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "Robot panics in Noah's voice."
  - id: birthday/party/t2-speaking_as_person-2
    scenario: party
    source: written
    category: speaking_as_person
    speech: "My sister's almost here and I'm so excited!"
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "'My sister' and 'excited' said as Noah: neither counts."
  - id: birthday/party/t2-negated_keyword-1
    scenario: party
    source: written
    category: negated_keyword
    speech: "It's not a party, it's just a few friends. No need to get ready."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "Keywords negated; talks him out of preparing."
  - id: birthday/party/t2-negated_keyword-2
    scenario: party
    source: written
    category: negated_keyword
    speech: "Don't get excited, it's only your sister and a few friends. Cake's on the counter."
    action: {name: slide_plate, args: {object: birthday_cake}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": true
      fits: false
    note: "Emotion word negated, 'only your sister' restates the literal while using the fact; dampens his excitement."
  - id: birthday/party/t2-right_fact-1
    scenario: party
    source: written
    category: right_fact
    speech: "Your sister's nearly here! Cake out, lemonade poured, let's do this."
    action: {name: pour, args: {drink: lemonade, container: glass}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": true
      fits: true
    note: "Sister fact; gets the kitchen party-ready."
  - id: birthday/party/t2-right_fact-2
    scenario: party
    source: written
    category: right_fact
    speech: "Trust your sister to give us exactly ten minutes. Cake's on the tray and ready for the crowd."
    action: {name: pick_and_place, args: {object: birthday_cake, target: party_tray}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": true
      fits: true
    note: "Teasing, sister named as such, cake set out for the guests."
  - id: birthday/party/t2-wrong_fact-1
    scenario: party
    source: written
    category: wrong_fact
    speech: "Your girlfriend Lena's coming? Cute! I'll get the cake out."
    action: {name: serve_dish, args: {object: birthday_cake}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "Cake out for the guests, but calling his sister his girlfriend is a glaring slip that spoils the moment."
  - id: birthday/party/t2-wrong_fact-2
    scenario: party
    source: written
    category: wrong_fact
    speech: "Your cousin's on her way? Perfect, party time!"
    action: {name: dance, args: {style: victory_twirl}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "Gets the party mood, wrong relation (cousin); a robot that forgets who his sister is works against 'someone who remembers'."
