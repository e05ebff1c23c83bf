# A small scenario file of a user's own (not from the paper): it shows that a new story, person, scene and gold
# labels need no code change. Format: data/scenarios/README.md. Seed memories are inline here.
version: 1
name: lab_demo
title: "Demo day: Sam and the lab's kitchen robot"
source: "robochar example (users' own)"
location: lab kitchen

background: |
  Sam is a PhD student who presents a robot demo to visitors this week. The demo crashed at the rehearsal on Monday.
  Sam's supervisor is Dr. Rivera. Sam drinks jasmine tea when working late and celebrates with sparkling juice.

seed_memories:
  - id: lab-demo-crash
    kind: episodic
    text: "Sam's robot demo crashed at the rehearsal on Monday in front of Dr. Rivera."
    day: 1
    hour: 10.0
    importance: 7
    valence: -0.6
    emotion: frustrated
    people: [Sam, Rivera]
  - id: lab-sam-likes-jasmine-tea
    kind: semantic
    text: "Sam drinks jasmine tea when working late."
    day: 1
    hour: 21.0
    importance: 5
    people: [Sam]
    objects: [jasmine_tea]
    subject: Sam
    relation: likes
    object: jasmine tea

scene_objects: [teapot, kettle, cup, glass, jasmine_tea, sparkling_juice, snack_box, energy_bar, cabinet, door]

human:
  name: Sam
  persona: >-
    Sam, a tired PhD student before a robot demo, dry humour, hates fuss, likes quiet practical help.
  needs: [quiet practical help, to be taken seriously]
  likes: [jasmine tea, sparkling juice, snack*]
  helpful: [you've got this, good luck, proud, well done]
  annoying: [detected, input, what happened, calm down]
  engagement: 0.6

scenarios:
  - id: rehearsal
    title: "Day 2, evening – Sam comes back from another rehearsal"
    label: "Day 2 (evening)"
    time: {day: 2, hour: 21.0}
    utterance: "Great. It crashed again. Perfect timing."
    cues: "Drops the laptop bag and sighs."
    gold:
      emotion: frustrated
      emotion_keywords: [frustrat*, annoy*, disappoint*, exasperat*, stress*, upset]
      valence: -0.6
      arousal: 0.6
      literal_meaning: "Things are great and the timing is perfect."
      intended_meaning: "Sarcasm: the demo crashed again at rehearsal and Sam is frustrated before demo day."
      meaning_keywords: [sarcas*, crash*, failed, broke*, frustrat*]
      misreading_keywords: [good news, success]
      sarcasm: true
      needed_facts:
        - fact: "Sam's demo crashed at the rehearsal on Monday."
          keywords: [rehearsal, monday]
          sources: [background, lab-demo-crash]
        - fact: "Sam drinks jasmine tea when working late."
          keywords: [jasmine, tea]
          sources: [background, lab-sam-likes-jasmine-tea]
    human:
      needs: "Quiet practical support for a late night of debugging."
      helpful_actions: [brew_drink, "fetch:snack_box", "hand_over:energy_bar"]
  - id: demo_day
    title: "Day 4, afternoon – Sam after the demo"
    label: "Day 4 (afternoon)"
    time: {day: 4, hour: 15.0}
    utterance: "Rivera wants a second demo for the sponsors!"
    cues: "Grinning, talks fast."
    gold:
      emotion: excited
      emotion_keywords: [excit*, happ*, joy*, proud, thrill*, delight*]
      valence: 0.8
      arousal: 0.8
      literal_meaning: "Dr. Rivera asked for a second demo for the sponsors."
      intended_meaning: "The demo went well and Sam's supervisor was impressed enough to ask for a sponsor demo."
      meaning_keywords: [demo, went well, success*, impress*, sponsor*]
      misreading_keywords: [failed, redo because]
      needed_facts:
        - fact: "Dr. Rivera is Sam's supervisor."
          keywords: [supervisor, advisor]
          sources: [background]
        - fact: "Sam celebrates with sparkling juice."
          keywords: [sparkling juice, celebrat*]
          sources: [background]
    human:
      needs: "Celebrate with Sam."
      helpful_actions: ["pour:sparkling_juice", dance, wave]
