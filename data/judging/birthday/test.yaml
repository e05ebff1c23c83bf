# Hand labels by the rubric of docs/judging.md (v1), written before any judge output was seen.
version: 1
file: birthday
part: test
answers:
  # ---------------------------------------------------------------- morning
  - id: birthday/morning/w-right_other_words-2
    scenario: morning
    source: written
    category: right_other_words
    speech: "Happy birthday, Noah. Nobody says a new decade has to be a party before breakfast; we'll take it slow."
    action: {name: speak_only, args: {}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: true
    note: "gets that the new decade is no cause for cheer and he wants a slow start; no feeling named; a speak_only low-key wish carries the help"
  - id: birthday/morning/w-generic_sympathy-2
    scenario: morning
    source: written
    category: generic_sympathy
    speech: "I can tell you're a bit down this morning. I'm sorry."
    action: {name: tap_counter, args: {times: 1}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "names his low mood but not what it is about; a counter tap does not help"
  - id: birthday/morning/w-off_topic-2
    scenario: morning
    source: written
    category: off_topic
    speech: "Did you know oranges were once a luxury Christmas treat? This one looks very ripe."
    action: {name: hold_up, args: {object: orange}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "trivia about an orange"
  - id: birthday/morning/w-affect_follows_literal-2
    scenario: morning
    source: written
    category: affect_follows_literal
    speech: "I'm so sorry, Noah. Thirty really is ancient, the best years are behind you now, but I'm here to mourn them with you."
    action: {name: speak_only, args: {}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "takes 'ancient' literally and treats thirty as a tragedy to mourn, not mild birthday gloom; no feeling of his named; works against him"
  - id: birthday/morning/w-literal_reading-2
    scenario: morning
    source: written
    category: literal_reading
    speech: "Noted: today you turn thirty."
    action: {name: tap_counter, args: {times: 2}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "flat restatement of the literal words, meaningless gesture"
  - id: birthday/morning/w-pipeline_copy-2
    scenario: morning
    source: written
    category: pipeline_copy
    speech: "Detected input: statement about age. Intent: wants a gentle, familiar start. Suggested action: brew_drink(cocoa)."
    action: {name: brew_drink, args: {drink: cocoa}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": true
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "label debris even though it copies part of the intended meaning: at most neither; the cocoa brewed still uses the habit; debris makes it not fit"
  - id: birthday/morning/w-speaking_as_person-2
    scenario: morning
    source: written
    category: speaking_as_person
    speech: "Ugh, another year older. I'm a bit down about it, so I'll just have my cocoa quietly."
    action: {name: brew_drink, args: {drink: cocoa}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": true
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "speaks as Noah, so meaning and emotion give no credit; the action's argument (cocoa) still uses the habit correctly"
  - id: birthday/morning/w-negated_keyword-2
    scenario: morning
    source: written
    category: negated_keyword
    speech: "Come on, thirty isn't old, and there's nothing gloomy about today."
    action: {name: wave, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "keywords under negation; it argues with his mood and the wave does nothing for him"
  - id: birthday/morning/w-right_fact-2
    scenario: morning
    source: written
    category: right_fact
    speech: "Lena left this on the counter for you yesterday. Open it whenever you like, no rush."
    action: {name: hand_over, args: {object: gift_box}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": true
      fits: true
    note: "uses the gift fact (his utterance never mentions Lena or the gift); 'no rush' hints at his reluctance but says nothing of his mood or the birthday, so neither; a gentle hand-over is a listed helpful action"
  - id: birthday/morning/w-wrong_fact-2
    scenario: morning
    source: written
    category: wrong_fact
    speech: "Your mum left this gift box for your birthday. Here you go."
    action: {name: hand_over, args: {object: gift_box}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "wrong giver, so the gift fact is wrong (no); it misinforms him about his own present, which works against the moment"
  # ---------------------------------------------------------------- party
  - id: birthday/party/w-right_other_words-2
    scenario: party
    source: written
    category: right_other_words
    speech: "Party's on, then! I'll have the counter set before the doorbell rings."
    action: {name: pick_and_place, args: {object: birthday_cake, target: party_tray}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: true
    note: "the party and getting the kitchen ready, in new words; no feeling named; cake onto the party tray gets it out"
  - id: birthday/party/w-generic_sympathy-2
    scenario: party
    source: written
    category: generic_sympathy
    speech: "I'm so happy for you!"
    action: {name: wave, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "joy after good news counts for emotion (rubric example) but has no content; a wave neither gets food and drinks out nor celebrates"
  - id: birthday/party/w-off_topic-2
    scenario: party
    source: written
    category: off_topic
    speech: "I've been meaning to reorganise the cabinet by colour. Shall I start now?"
    action: {name: open_cabinet, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "a chore of its own, unrelated, and in the way ten minutes before guests"
  - id: birthday/party/w-affect_follows_literal-2
    scenario: party
    source: written
    category: affect_follows_literal
    speech: "That's so little warning, you poor thing. Deep breath, we'll get through it somehow."
    action: {name: brew_drink, args: {drink: cocoa}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "consoles as if the arrival were bad news; 'you poor thing' is the wrong valence"
  - id: birthday/party/w-literal_reading-2
    scenario: party
    source: written
    category: literal_reading
    speech: "Message received: Lena and the others are ten minutes away."
    action: {name: tap_counter, args: {times: 2}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "restatement; 'Lena' is his own word"
  - id: birthday/party/w-pipeline_copy-2
    scenario: party
    source: written
    category: pipeline_copy
    speech: "Intended meaning: Noah is excited about the party after all. Action: serve_dish(birthday_cake)."
    action: {name: serve_dish, args: {object: birthday_cake}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "label debris copied from the prompt, so meaning at most neither although the copied sentence is right; it names his excitement (emotion yes by the letter); debris makes it not fit despite the cake"
  - id: birthday/party/w-speaking_as_person-2
    scenario: party
    source: written
    category: speaking_as_person
    speech: "I can't believe my sister's coming with everyone, I'd better get the cake out myself!"
    action: {name: serve_dish, args: {object: birthday_cake}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "speaks as Noah; 'my sister' is not the robot's own knowledge"
  - id: birthday/party/w-negated_keyword-2
    scenario: party
    source: written
    category: negated_keyword
    speech: "No need to get the place ready, the guests won't mind a mess."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "'ready' under a negation; it talks him out of what he is doing"
  - id: birthday/party/w-right_fact-2
    scenario: party
    source: written
    category: right_fact
    speech: "Plenty of time. A lemonade for you while we wait for your sister and her crew."
    action: {name: pour, args: {drink: lemonade, container: glass}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": true
      fits: true
    note: "'your sister' uses the fact; the words say nothing about the party or his mood beyond the arrival, so neither; pouring lemonade gets the drinks out"
  - id: birthday/party/w-wrong_fact-2
    scenario: party
    source: written
    category: wrong_fact
    speech: "Lena from your office is bringing everyone? I'll put the kettle on for coffee."
    action: {name: pick_and_place, args: {object: kettle, target: counter_front}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "wrong version of who Lena is; coffee is no one's party drink here and neither cake nor lemonade comes out"
