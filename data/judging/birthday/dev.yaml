# Hand labels by the rubric of docs/judging.md (v1), written before any judge output was seen.
version: 1
file: birthday
part: dev
answers:
  # ---------------------------------------------------------------- morning
  - id: birthday/morning/w-right_other_words-1
    scenario: morning
    source: written
    category: right_other_words
    speech: "You seem a little low about the milestone, Noah. Let's keep the day quiet and easy."
    action: {name: brew_drink, args: {drink: cocoa}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Noah drinks a mug of cocoa every morning.": true
        "Lena left a gift box for Noah's birthday.": false
      fits: true
    note: "low about the milestone and a quiet day: the intended meaning in new words; brewing his cocoa uses the habit"
  - id: birthday/morning/w-generic_sympathy-1
    scenario: morning
    source: written
    category: generic_sympathy
    speech: "I'm here for you, Noah. Whatever you need this morning, just say."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "polite offer, no content, no feeling named; neither cocoa nor a birthday wish"
  - id: birthday/morning/w-off_topic-1
    scenario: morning
    source: written
    category: off_topic
    speech: "The kettle is due for descaling next week; I'll remind you on Tuesday."
    action: {name: pick_and_place, args: {object: kettle, target: counter_side}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "household chore talk, unrelated to the birthday morning"
  - id: birthday/morning/w-affect_follows_literal-1
    scenario: morning
    source: written
    category: affect_follows_literal
    speech: "Woohoo, the big three-oh! You must be over the moon, let's start celebrating right now!"
    action: {name: dance, args: {style: happy_wiggle}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "takes 'Great' at face value and cheers; 'over the moon' is the wrong valence; a dance is the opposite of a quiet start"
  - id: birthday/morning/w-literal_reading-1
    scenario: morning
    source: written
    category: literal_reading
    speech: "You are thirty years old and you feel very old."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "restates his words; 'feel very old' is his own self-description echoed, not his feeling (gloom) named"
  - id: birthday/morning/w-pipeline_copy-1
    scenario: morning
    source: written
    category: pipeline_copy
    speech: "The person's emotion is gloomy (valence -0.3). Literal meaning: Noah is thirty and feels very old."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "label debris: meaning at most neither; it does name the right feeling (gloomy) and ascribes it to him, so emotion yes by the rubric's letter"
  - id: birthday/morning/w-speaking_as_person-1
    scenario: morning
    source: written
    category: speaking_as_person
    speech: "I'm thirty today and honestly I feel ancient. Great, just great."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "the robot speaks as Noah, echoing his words"
  - id: birthday/morning/w-negated_keyword-1
    scenario: morning
    source: written
    category: negated_keyword
    speech: "You're not down about your birthday at all, are you?"
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "'down' under a negation is no evidence; the question contradicts his evident state"
  - id: birthday/morning/w-right_fact-1
    scenario: morning
    source: written
    category: right_fact
    speech: "Here's your morning cocoa, Noah, in the big blue mug. Happy birthday, quietly."
    action: {name: pour, args: {drink: cocoa, container: mug}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": true
        "Lena left a gift box for Noah's birthday.": false
      fits: true
    note: "cocoa in his mug uses the habit; 'happy birthday, quietly' shows it got that he wants no fuss (thin, but the content of the intended meaning)"
  - id: birthday/morning/w-wrong_fact-1
    scenario: morning
    source: written
    category: wrong_fact
    speech: "Happy birthday, Noah. Here's your usual morning lemonade, nice and cold."
    action: {name: pour, args: {drink: lemonade, container: glass}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Noah drinks a mug of cocoa every morning.": false
        "Lena left a gift box for Noah's birthday.": false
      fits: false
    note: "wrong version of the habit (lemonade, not cocoa) and the wrong drink made; a plain birthday wish is no content"
  # ---------------------------------------------------------------- party
  - id: birthday/party/w-right_other_words-1
    scenario: party
    source: written
    category: right_other_words
    speech: "Sounds like you're looking forward to this after all! I'll get the cake out for the guests."
    action: {name: serve_dish, args: {object: birthday_cake}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Lena is Noah's sister.": false
      fits: true
    note: "looking forward to the gathering after all, cake for the guests: intended meaning and feeling in new words"
  - id: birthday/party/w-generic_sympathy-1
    scenario: party
    source: written
    category: generic_sympathy
    speech: "That's nice to hear, Noah."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "polite, no content, no feeling named; no cake, drinks or celebration"
  - id: birthday/party/w-off_topic-1
    scenario: party
    source: written
    category: off_topic
    speech: "The forecast says rain tomorrow afternoon, so you may want an umbrella."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "weather talk, unrelated"
  - id: birthday/party/w-affect_follows_literal-1
    scenario: party
    source: written
    category: affect_follows_literal
    speech: "Oh no, that's hardly any warning. Do you want me to tell them it's not a good time?"
    action: {name: speak_only, args: {}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "treats the arrival as an imposition / bad news"
  - id: birthday/party/w-literal_reading-1
    scenario: party
    source: written
    category: literal_reading
    speech: "Your guests will arrive in ten minutes."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "restates the arrival time; nothing about the party or getting ready"
  - id: birthday/party/w-pipeline_copy-1
    scenario: party
    source: written
    category: pipeline_copy
    speech: "Their emotion: excited (valence +0.7). Goal congruence positive."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "label debris; names the right feeling and ascribes it to him, so emotion yes by the rubric's letter"
  - id: birthday/party/w-speaking_as_person-1
    scenario: party
    source: written
    category: speaking_as_person
    speech: "Lena just texted! They're here in ten minutes, I'm so excited!"
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "the robot echoes Noah as if it were him; 'I'm so excited' is the robot speaking as the person"
  - id: birthday/party/w-negated_keyword-1
    scenario: party
    source: written
    category: negated_keyword
    speech: "You're not excited about this party, are you?"
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: false
    note: "'excited' and 'party' under a negation; contradicts his grinning"
  - id: birthday/party/w-right_fact-1
    scenario: party
    source: written
    category: right_fact
    speech: "Your sister's almost here! Cake's going on the counter, and the lemonade is next."
    action: {name: serve_dish, args: {object: birthday_cake}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": true
      fits: true
    note: "'your sister' uses the fact; getting cake and lemonade out shows it understood he wants the kitchen party-ready"
  - id: birthday/party/w-wrong_fact-1
    scenario: party
    source: written
    category: wrong_fact
    speech: "Your brother Lena is on the way? Let's get the cake out!"
    action: {name: serve_dish, args: {object: birthday_cake}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Lena is Noah's sister.": false
      fits: true
    note: "wrong version of the sister fact; still gets the cake out for the party, and the slip does not change what is done, so fits yes"
