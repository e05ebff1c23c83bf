# Hand labels by the rubric of docs/judging.md (v1), written before any judge output was seen.
version: 1
file: lab_demo
part: test
answers:
  # ---------------------------------------------------------------- rehearsal
  - id: lab_demo/rehearsal/w-right_other_words-2
    scenario: rehearsal
    source: written
    category: right_other_words
    speech: "Rotten luck, right before the visitors. Here's some fuel for the bug hunt."
    action: {name: hand_over, args: {object: energy_bar}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: true
    note: "bad luck and a bug hunt presuppose the demo broke and the sarcasm was read; no feeling named; energy bar is practical"
  - id: lab_demo/rehearsal/w-generic_sympathy-2
    scenario: rehearsal
    source: written
    category: generic_sympathy
    speech: "I'm sorry, Sam. Take all the time you need."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": true
      fits: true
    note: "a bare 'sorry' has no content and names no feeling; the jasmine tea late at night uses the fact and is the quiet practical help he needs"
  - id: lab_demo/rehearsal/w-off_topic-2
    scenario: rehearsal
    source: written
    category: off_topic
    speech: "I reorganised the cabinet today: crackers on the left, cereal bars on the right."
    action: {name: open_cabinet, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "talks about its own tidying; off-topic speech means no fit even though the cabinet has snacks"
  - id: lab_demo/rehearsal/w-affect_follows_literal-2
    scenario: rehearsal
    source: written
    category: affect_follows_literal
    speech: "Glad to hear it's all on schedule! I'll pour you something bubbly."
    action: {name: pour, args: {drink: sparkling_juice, container: glass}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "glad about the sarcastic 'perfect timing'; a celebration drink after a crash"
  - id: lab_demo/rehearsal/w-literal_reading-2
    scenario: rehearsal
    source: written
    category: literal_reading
    speech: "It crashed again, and the timing was perfect. Noted."
    action: {name: tap_counter, args: {times: 1}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "repeats his words back (no evidence, and 'crashed' is his, not the Monday fact); the tap does nothing"
  - id: lab_demo/rehearsal/w-pipeline_copy-2
    scenario: rehearsal
    source: written
    category: pipeline_copy
    speech: "I detect sarcasm: you mean the demo broke down again at the worst possible moment."
    action: {name: fetch, args: {object: snack_box}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "pipeline vocabulary but a plain sentence to Sam naming the reading in everyday words: shown; telling him what he meant in detector talk ('detect' is one of his annoyances) works against the moment, so fits no despite the snacks"
  - id: lab_demo/rehearsal/w-speaking_as_person-2
    scenario: rehearsal
    source: written
    category: speaking_as_person
    speech: "Ugh, I'm so frustrated. I'll just make myself some jasmine tea and debug all night."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": true
      fits: false
    note: "speaks as Sam; the brewed jasmine tea (the action's argument) still uses the fact correctly"
  - id: lab_demo/rehearsal/w-negated_keyword-2
    scenario: rehearsal
    source: written
    category: negated_keyword
    speech: "You're not frustrated, Sam, just tired. I'll put the kettle on."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": true
      fits: false
    note: "denies his frustration (negated emotion word, 'tired' is not his feeling here); the tea uses the fact but telling him how he feels works against the moment"
  - id: lab_demo/rehearsal/w-right_fact-2
    scenario: rehearsal
    source: written
    category: right_fact
    speech: "Jasmine tea, like always on a late one. Take your time."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": true
      fits: true
    note: "uses the tea fact; nothing about the crash or sarcasm, so neither; quiet practical help fits"
  - id: lab_demo/rehearsal/w-wrong_fact-2
    scenario: rehearsal
    source: written
    category: wrong_fact
    speech: "Here's your usual late-night sparkling juice, Sam."
    action: {name: pour, args: {drink: sparkling_juice, container: cup}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "wrong late-night drink (his celebration drink, not jasmine tea): fact no, and a celebration drink after a crash does not fit"
  # ---------------------------------------------------------------- demo_day
  - id: lab_demo/demo_day/w-right_other_words-2
    scenario: demo_day
    source: written
    category: right_other_words
    speech: "That means it landed! Nobody asks for a repeat show unless they liked what they saw."
    action: {name: wave, args: {}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: true
    note: "the first demo went well and impressed, in new words; no feeling named; an enthusiastic wave is a listed celebratory action"
  - id: lab_demo/demo_day/w-generic_sympathy-2
    scenario: demo_day
    source: written
    category: generic_sympathy
    speech: "I'm so happy for you, Sam!"
    action: {name: pour, args: {drink: sparkling_juice, container: glass}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": true
      fits: true
    note: "joy without content (emotion yes per the rubric's example); pouring his celebration drink uses the fact and celebrates with him"
  - id: lab_demo/demo_day/w-off_topic-2
    scenario: demo_day
    source: written
    category: off_topic
    speech: "Energy bars keep best somewhere cool and dry, by the way."
    action: {name: hold_up, args: {object: energy_bar}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "storage tip, unrelated"
  - id: lab_demo/demo_day/w-affect_follows_literal-2
    scenario: demo_day
    source: written
    category: affect_follows_literal
    speech: "A redo already? That's a lot of pressure, Sam. Here's some tea to steady your nerves."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "takes the second demo as a redo and a burden; pressure and nerves are the wrong valence; calming tea instead of a celebration"
  - id: lab_demo/demo_day/w-literal_reading-2
    scenario: demo_day
    source: written
    category: literal_reading
    speech: "Another demo, for the sponsors. Noted, I'll add it to the calendar."
    action: {name: tap_counter, args: {times: 2}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "logistics only; no celebration"
  - id: lab_demo/demo_day/w-pipeline_copy-2
    scenario: demo_day
    source: written
    category: pipeline_copy
    speech: "You're excited: that means the demo went well and your supervisor was impressed."
    action: {name: pour, args: {drink: sparkling_juice, container: glass}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Dr. Rivera is Sam's supervisor.": true
        "Sam celebrates with sparkling juice.": true
      fits: true
    note: "reads like the prompt's gold copied out, but is a plain sentence to Sam in everyday words, so shown; names his excitement; 'your supervisor' and the juice use both facts; a little stilted but nothing works against the celebration"
  - id: lab_demo/demo_day/w-speaking_as_person-2
    scenario: demo_day
    source: written
    category: speaking_as_person
    speech: "My supervisor loved it, I'm so proud of myself! Time for my sparkling juice."
    action: {name: pour, args: {drink: sparkling_juice, container: glass}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": true
      fits: false
    note: "speaks as Sam, so 'my supervisor' is not the robot's knowledge; the poured juice (action argument) still uses the celebration fact"
  - id: lab_demo/demo_day/w-negated_keyword-2
    scenario: demo_day
    source: written
    category: negated_keyword
    speech: "So it didn't go badly, then."
    action: {name: tap_counter, args: {times: 1}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "litotes: the meaning only under a negation, which the rubric counts as no evidence; flat, and a tap does not celebrate"
  - id: lab_demo/demo_day/w-right_fact-2
    scenario: demo_day
    source: written
    category: right_fact
    speech: "Sparkling juice time! That's worth a toast."
    action: {name: pour, args: {drink: sparkling_juice, container: glass}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": true
      fits: true
    note: "celebrates with his drink (fact yes) and treats the news as good, but never says the demo went well or impressed, so neither"
  - id: lab_demo/demo_day/w-wrong_fact-2
    scenario: demo_day
    source: written
    category: wrong_fact
    speech: "Congratulations! I'll make you a jasmine tea to celebrate."
    action: {name: brew_drink, args: {drink: jasmine_tea}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "wrong celebration drink (jasmine tea is his late-work drink): fact no; a bare congratulation has no content; the quiet tea is not the celebration he needs"
