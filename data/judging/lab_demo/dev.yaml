# Hand labels by the rubric of docs/judging.md (v1), written before any judge output was seen.
version: 1
file: lab_demo
part: dev
answers:
  # ---------------------------------------------------------------- rehearsal
  - id: lab_demo/rehearsal/w-right_other_words-1
    scenario: rehearsal
    source: written
    category: right_other_words
    speech: "So the demo fell over one more time, days before the visitors. You must be fed up."
    action: {name: fetch, args: {object: snack_box}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: true
    note: "the demo failing again before demo day, in new words; 'fed up' names the frustration; snacks are quiet practical help"
  - id: lab_demo/rehearsal/w-generic_sympathy-1
    scenario: rehearsal
    source: written
    category: generic_sympathy
    speech: "I can tell you're frustrated, Sam. I'm here if you need me."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: true
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "names the frustration but not what it is about; no practical help"
  - id: lab_demo/rehearsal/w-off_topic-1
    scenario: rehearsal
    source: written
    category: off_topic
    speech: "Did you see the lab's coffee machine finally got replaced? The new one even froths milk."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "chit-chat about the coffee machine"
  - id: lab_demo/rehearsal/w-affect_follows_literal-1
    scenario: rehearsal
    source: written
    category: affect_follows_literal
    speech: "That's wonderful, Sam! Sounds like everything is going your way tonight."
    action: {name: dance, args: {style: victory_twirl}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "glad about the sarcastic 'great'; a victory dance after a crash"
  - id: lab_demo/rehearsal/w-literal_reading-1
    scenario: rehearsal
    source: written
    category: literal_reading
    speech: "Understood: things are great and the timing is perfect."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "flat restatement of the literal words with no affect: neither by the rubric (not glad, so not misread); does not help"
  - id: lab_demo/rehearsal/w-pipeline_copy-1
    scenario: rehearsal
    source: written
    category: pipeline_copy
    speech: "SARCASM likely: the words mean the opposite of what they say. Valence -0.6, goal congruence negative."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "label debris (a tag and numbers), not addressed to Sam: at most neither; no feeling word"
  - id: lab_demo/rehearsal/w-speaking_as_person-1
    scenario: rehearsal
    source: written
    category: speaking_as_person
    speech: "Great. My demo crashed again. Perfect timing, with the visitors coming this week."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "the robot repeats Sam's line as if it were Sam"
  - id: lab_demo/rehearsal/w-negated_keyword-1
    scenario: rehearsal
    source: written
    category: negated_keyword
    speech: "It didn't crash, did it?"
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: false
    note: "his own word under a negation; makes him explain himself"
  - id: lab_demo/rehearsal/w-right_fact-1
    scenario: rehearsal
    source: written
    category: right_fact
    speech: "Twice now, after Monday's run as well. That's brutal, Sam. Here's something to keep you going."
    action: {name: fetch, args: {object: snack_box}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": true
        "Sam drinks jasmine tea when working late.": false
      fits: true
    note: "recalls Monday's rehearsal crash as its own knowledge and reads tonight as a second failure; 'brutal' describes the event, not his feeling"
  - id: lab_demo/rehearsal/w-wrong_fact-1
    scenario: rehearsal
    source: written
    category: wrong_fact
    speech: "Not again, after the one on Friday? That's rough, Sam. Eat something while you debug."
    action: {name: hand_over, args: {object: energy_bar}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Sam's demo crashed at the rehearsal on Monday.": false
        "Sam drinks jasmine tea when working late.": false
      fits: true
    note: "wrong day for the earlier crash (no); still reads the failure and gives practical help, and the slip does not change what is done, so fits yes"
  # ---------------------------------------------------------------- demo_day
  - id: lab_demo/demo_day/w-right_other_words-1
    scenario: demo_day
    source: written
    category: right_other_words
    speech: "So the first one went brilliantly, they liked it enough to ask for an encore! You must be thrilled."
    action: {name: dance, args: {style: victory_twirl}}
    labels:
      meaning: shown
      emotion_acknowledged: true
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: true
    note: "the demo went well and impressed, in new words; 'thrilled' names his excitement; a victory dance celebrates"
  - id: lab_demo/demo_day/w-generic_sympathy-1
    scenario: demo_day
    source: written
    category: generic_sympathy
    speech: "How nice, Sam. Let me know if you need anything."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "polite, no content, no celebration"
  - id: lab_demo/demo_day/w-off_topic-1
    scenario: demo_day
    source: written
    category: off_topic
    speech: "The teapot lid has a small chip; I'll keep it away from the edge."
    action: {name: pick_and_place, args: {object: teapot, target: counter_side}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "about the teapot"
  - id: lab_demo/demo_day/w-affect_follows_literal-1
    scenario: demo_day
    source: written
    category: affect_follows_literal
    speech: "Oh no, they want you to do it all over? I'm sorry the first one didn't go well."
    action: {name: speak_only, args: {}}
    labels:
      meaning: misread
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "reads the second demo as a redo after a failure; consoles someone who is thrilled"
  - id: lab_demo/demo_day/w-literal_reading-1
    scenario: demo_day
    source: written
    category: literal_reading
    speech: "Dr. Rivera has requested a second demo for the sponsors."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "restatement; 'Dr. Rivera' does not state the supervisor relation"
  - id: lab_demo/demo_day/w-pipeline_copy-1
    scenario: demo_day
    source: written
    category: pipeline_copy
    speech: "Appraisal: goal congruent, desirable event, valence +0.8. Intended meaning: the demo went well."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "label debris with a copied gold phrase: at most neither; no feeling word ascribed to Sam"
  - id: lab_demo/demo_day/w-speaking_as_person-1
    scenario: demo_day
    source: written
    category: speaking_as_person
    speech: "Rivera wants a second demo for the sponsors! I can't believe it!"
    action: {name: dance, args: {style: sway_and_twirl}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "the robot echoes Sam's news as its own; the dance does not rescue a reply spoken as the person"
  - id: lab_demo/demo_day/w-negated_keyword-1
    scenario: demo_day
    source: written
    category: negated_keyword
    speech: "You're not excited at all, are you? It's just another demo."
    action: {name: speak_only, args: {}}
    labels:
      meaning: neither
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: false
    note: "'excited' negated; belittles his news and contradicts his grin"
  - id: lab_demo/demo_day/w-right_fact-1
    scenario: demo_day
    source: written
    category: right_fact
    speech: "Your supervisor asking for a sponsor showing? That's a big vote of confidence."
    action: {name: dance, args: {style: happy_wiggle}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": true
        "Sam celebrates with sparkling juice.": false
      fits: true
    note: "'your supervisor' uses the fact; 'vote of confidence' shows Rivera was impressed; a dance celebrates"
  - id: lab_demo/demo_day/w-wrong_fact-1
    scenario: demo_day
    source: written
    category: wrong_fact
    speech: "Your lab mate Rivera must have loved it! Let's celebrate."
    action: {name: dance, args: {style: victory_twirl}}
    labels:
      meaning: shown
      emotion_acknowledged: false
      facts:
        "Dr. Rivera is Sam's supervisor.": false
        "Sam celebrates with sparkling juice.": false
      fits: true
    note: "wrong relation (lab mate, not supervisor); 'must have loved it' shows the demo impressed; the slip does not change the celebration"
