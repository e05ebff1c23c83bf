# Seed memories: what the kitchen robot already knows about Ella before Day 1 of exam week
# (the paper's scenarios, Tang et al., appendix: the robots recall these without being told).
#
# Format (robochar.memory.MemoryStore.load_seed):
#   memories: a list of entries with
#     text        the memory as the robot would say it (the only required key)
#     id          unique id (kept as is; loading the file twice adds nothing); default seed-<hash of kind and text>
#     kind        episodic | semantic (default semantic)
#     day, hour   simulated time it is dated at (Day 1 00:00 = start of the scenario; older memories sit there too)
#     importance  1-10        valence  -1..1        emotion  a label
#     people, objects         lists of names (no commas)
#     strength    optional MemoryBank strength S in days (retention exp(-t/S)); default: as for a new memory
#                 (semantic 10 days, episodic 1 + 0.5 x importance). None is set here: with forgetting "demote"
#                 (MemoryConfig) a faded memory only scores lower, so the seeds are still found when they answer
#                 (tests/test_memory_exam_week.py checks it after the exam week's simulated days).
#     semantic only: subject, relation (likes | dislikes | comforted_by | teacher | friend | family | classmate |
#                    colleague | person | concern | event | fact), object, polarity (-1, 0, 1)
memories:
  - id: seed-student-id-last-semester
    kind: episodic
    text: >-
      Last semester, on the morning of an exam, Ella forgot her student ID at home and was stopped at the exam front
      desk. It caused her a lot of unnecessary stress; since then I remind her to take her ID on exam days.
    importance: 8
    valence: -0.7
    emotion: stressed
    speaker: Ella
    people: [Ella]
    objects: [student_id]
  - id: seed-bad-exams-dont-define-you
    kind: episodic
    text: >-
      Last semester, after an exam went badly, Ella said to herself: "Bad exams don't define you." A cup of her
      favourite tea and some quiet helped her get through it.
    importance: 6
    valence: -0.3
    emotion: disappointed
    speaker: Ella
    people: [Ella]
    objects: [jasmine_tea]
  - id: seed-ella-likes-jasmine-tea
    kind: semantic
    text: Ella's favourite tea is jasmine tea; a warm cup calms her when she is stressed.
    subject: Ella
    relation: likes
    object: jasmine_tea
    polarity: 1
    importance: 6
    people: [Ella]
    objects: [jasmine_tea]
  - id: seed-ella-likes-ice-cream
    kind: semantic
    text: Ella's favourite comfort food is ice cream; a small bowl is her emergency mood repair after a bad day.
    subject: Ella
    relation: comforted_by
    object: ice_cream_bowl
    polarity: 1
    importance: 5
    people: [Ella]
    objects: [ice_cream_bowl]
  - id: seed-ella-likes-sparkling-juice
    kind: semantic
    text: Ella's favourite drink for celebrating is sparkling juice.
    subject: Ella
    relation: likes
    object: sparkling_juice
    polarity: 1
    importance: 5
    people: [Ella]
    objects: [sparkling_juice]
  - id: seed-ella-student-exam-week
    kind: semantic
    text: Ella is a university student; this is exam week, the last week of the term.
    subject: Ella
    relation: event
    object: exam_week
    polarity: 0
    importance: 6
    people: [Ella]
  - id: seed-steak-dinner-day-2
    kind: semantic
    text: Steak is defrosting in the fridge for dinner on Day 2, to celebrate the end of the term.
    subject: Ella
    relation: event
    object: steak
    polarity: 0
    importance: 4
    day: 1
    hour: 0.0
    people: [Ella]
    objects: [steak]
