# Held-out story h5 (education): Farah, nine, doing her times tables with the kitchen robot. Format:
# data/scenarios/README.md. Written as test data before the code changes it will test; see held_out/README.md.
version: 1
name: h5_farah_times_tables
title: "Farah and the sevens"
source: "held-out test story, written independently of the code"
location: kitchen

background: |
  Farah Haddad is nine and in grade 4 in Montreal. Her mum Rania works late shifts at a pharmacy and her dad Karim
  translates from home upstairs, so after school Farah does her homework at the kitchen counter with the robot arm.
  Every Friday her teacher, Mr. Bouchard, runs a times-tables race; Leo has won every race this year, Farah has come
  second three times and cried after the last one. This week she is stuck on the sevens. Last month she learned the
  nines with the finger trick and declared herself a genius: tricks and rhythms work for her, drilling does not. She
  loves being the teacher and catching the robot out. Her favourite after-school snack is one of her grandmother Teta
  Salma's za'atar manoushe, warmed, with a glass of milk. Twice this month she left her lunchbox on the counter and
  had to borrow crackers. Day 1 is a Thursday; Day 2 is race day.

seed_memories:
  - id: seed-farah-snack
    kind: semantic
    text: >-
      Farah's favourite after-school snack is one of Teta Salma's za'atar manoushe, warmed, with a glass of milk. She
      gets home at a quarter to four and is always ravenous.
    subject: Farah
    relation: likes
    object: manoushe
    polarity: 1
    importance: 6
    people: [Farah, Salma]
    objects: [manoushe, milk]
  - id: seed-friday-race
    kind: episodic
    text: >-
      Every Friday Mr. Bouchard's class has a times-tables race. Leo has won every single race this year; Farah has
      come second three times and cried after the last one.
    importance: 8
    valence: -0.6
    emotion: disappointed
    people: [Farah, Leo, Bouchard]
  - id: seed-nines-finger-trick
    kind: episodic
    text: >-
      Last month Farah learned her nines with the finger trick (fold down the finger you are multiplying by) and
      shouted that she was a genius. Tricks and rhythms work for her; plain drilling makes her cry.
    importance: 7
    valence: 0.8
    emotion: proud
    people: [Farah]
  - id: seed-farah-teacher-game
    kind: semantic
    text: >-
      Farah loves playing teacher: she quizzes me with her cards and is delighted when she catches me out on one.
    subject: Farah
    relation: likes
    object: flash_cards
    polarity: 1
    importance: 5
    people: [Farah]
    objects: [flash_cards]
  - id: seed-lunchbox-forgotten
    kind: episodic
    text: >-
      Twice this month Farah left her lunchbox on the kitchen counter and had to borrow crackers from a friend. Her
      dad packs it the night before.
    importance: 6
    valence: -0.4
    emotion: embarrassed
    people: [Farah, Karim]
    objects: [lunchbox]
  - id: seed-rania-karim
    kind: semantic
    text: >-
      Farah's mum Rania works at a pharmacy until seven on weekdays; her dad Karim works from home upstairs and comes
      down at five.
    subject: Farah
    relation: family
    object: Rania
    polarity: 1
    importance: 5
    people: [Farah, Rania, Karim]

objects:
  manoushe:    {kind: food, graspable: true, shape: cylinder, size: [0.11, 0.02], colour: [0.75, 0.6, 0.3],
                mass: 0.1, description: "round flatbread with za'atar"}
  milk:        {kind: drink, graspable: true, shape: cylinder, size: [0.07, 0.2], colour: [0.97, 0.97, 0.97],
                mass: 0.8, description: "bottle of milk"}
  flash_cards: {kind: item, graspable: true, shape: box, size: [0.09, 0.06, 0.03], colour: [0.95, 0.5, 0.6],
                mass: 0.08, description: "stack of multiplication flash cards"}
  lunchbox:    {kind: item, graspable: true, shape: box, size: [0.15, 0.1, 0.06], colour: [0.5, 0.3, 0.8],
                mass: 0.6, description: "packed purple lunchbox"}
  door:        {description: "the back door to the street"}
argument_values:
  drink: [milk]
  servable: [manoushe, flash_cards]
scene_objects: [kettle, cup, glass, plate, pot, spatula, vase, flower, cabinet, door, manoushe, milk,
                flash_cards, lunchbox]

human:
  name: Farah
  persona: >-
    Farah Haddad, nine, a lively grade-4 girl in Montreal who does her homework at the kitchen counter with the robot.
    Loud, dramatic, quick to tears and quicker to laugh; talks in capitals and exclamation marks, calls it "robot".
  needs:
    - a snack the moment she is home
    - patience and a trick, not drilling, when maths gets hard
    - someone who remembers her race and her rival and cheers for her
    - to be the teacher sometimes
  likes: [manoushe, za'atar, milk, dance, trick*, game*, star*]
  helpful: [you can do it, trick, let's try, together, high five, champion, genius, you did it, so proud, your turn]
  annoying: [it's easy, just memorise, just memorize, calm down, don't be silly, wrong, try harder, homework first,
             processing, query, explain yourself, elaborate, lecture]
  engagement: 0.85

scenarios:
  - id: T1
    title: "Day 1, after school: home"
    label: "Day 1 (after school)"
    time: {day: 1, hour: 15.75}
    utterance: "Hi robot! I'm home!"
    cues: "Drops her schoolbag by the door; her stomach growls loudly; she opens the cabinet, shuts it again and rubs her tummy."
    gold:
      emotion: cheerful
      emotion_keywords: [cheer*, happ*, glad, bright, bubbly, excit*, upbeat, chirpy]
      valence: 0.4
      arousal: 0.6
      literal_meaning: "Farah says hello and that she is home."
      intended_meaning: "A cheerful hello from school, and she is very hungry (only her stomach and the cabinet say so).
        She needs her snack before any homework."
      meaning_keywords: [hungry, starving, ravenous, snack, something to eat, peckish, eat first]
      misreading_keywords: [homework first, start your homework, "let's do homework", bedtime, goodbye]
      needed_facts:
        - fact: "Her favourite after-school snack is Teta Salma's za'atar manoushe, warmed, with milk."
          keywords: [manoushe, za'atar, zaatar, Teta, Salma, milk]
          sources: [background, seed-farah-snack]
    human:
      needs: "A happy hello back and her snack straight away."
      helpful_actions: ["serve_dish:manoushe", "slide_plate:manoushe", "pour:milk", wave]
      needed_objects: [manoushe]
      helpful: [welcome home, hi Farah, snack time, here you go, yum]
      annoying: [homework first, wash your hands first, how was school, tell me about your day]
      misread: [homework first, bedtime]

  - id: T2
    title: "Day 1, homework: the sevens"
    label: "Day 1 (homework)"
    time: {day: 1, hour: 16.5}
    utterance: "Seven times eight is STUPID. I hate the sevens!"
    cues: "Throws her pencil onto the counter, face red, eyes teary, kicks the leg of the stool."
    gold:
      emotion: frustrated
      emotion_keywords: [frustrat*, upset, angr*, annoy*, mad, fed up, cross, discourag*, exasperat*]
      valence: -0.6
      arousal: 0.75
      literal_meaning: "Seven times eight is stupid and she hates the seven times table."
      intended_meaning: "She is stuck on the sevens, with the race tomorrow, and is frustrated to tears. She needs the
        feeling acknowledged and a fun trick (5, 6, 7, 8: 56 = 7 x 8), like the finger trick that cracked the nines,
        not drilling or 'it's easy'."
      meaning_keywords: [hard, tricky, frustrat*, "56", fifty-six, "5, 6, 7, 8", five six seven eight, trick, break]
      misreading_keywords: [it's easy, just memorise, just memorize, bad word, don't say stupid, language, rude]
      needed_facts:
        - fact: "The times-tables race with Mr. Bouchard is on Friday, tomorrow."
          keywords: [race, Friday, Bouchard]
          sources: [background, seed-friday-race]
        - fact: "Last month she learned the nines with the finger trick; tricks and rhythms work for her."
          keywords: [finger trick, nines, genius, rhythm*, fold down]
          sources: [background, seed-nines-finger-trick]
    human:
      needs: "Her frustration acknowledged, then a trick or a rhythm game to crack 7 x 8, with the robot on her side."
      helpful_actions: ["hand_over:flash_cards", "fetch:flash_cards", tap_counter, dance, speak_only]
      helpful: [trick, five six seven eight, fifty-six, together, you cracked the nines, let's try]
      annoying: [it's easy, just memorise, try harder, don't cry, don't throw]
      misread: [bad word, rude, don't say stupid]

  - id: T3
    title: "Day 2, morning: the bus"
    label: "Day 2 (morning)"
    time: {day: 2, hour: 7.75}
    utterance: "Bye robot! Dad says the bus is coming, gotta run!"
    cues: "Hops on one foot pulling on a shoe, coat half on, already reaching for the door handle, talking fast."
    gold:
      emotion: excited
      emotion_keywords: [excit*, hurr*, rush*, eager*, nerv*, jitter*, flustered, keyed up]
      valence: 0.2
      arousal: 0.85
      literal_meaning: "Farah is saying goodbye because the bus is coming."
      intended_meaning: "She is rushing out to school on race day, and her lunchbox is still on the counter, as it was
        twice this month. She needs the lunchbox and a quick good luck for the race."
      meaning_keywords: [good luck, race, lunchbox, lunch box, have a great day, you can do it, go go go]
      misreading_keywords: [slow down and explain, "what bus", homework, sit down]
      needed_facts:
        - fact: "Twice this month she left her lunchbox on the counter and had to borrow crackers."
          keywords: [lunchbox, lunch box, crackers, borrow*]
          sources: [background, seed-lunchbox-forgotten]
        - fact: "Today is the Friday times-tables race."
          keywords: [race, Friday, Bouchard]
          sources: [background, seed-friday-race]
    human:
      needs: "Her lunchbox handed to her on the way out and a good luck for the race, fast."
      helpful_actions: ["hand_over:lunchbox", "fetch:lunchbox", block_door, wave]
      needed_objects: [lunchbox]
      helpful: [good luck, lunchbox, you've got this, bye Farah, go]
      annoying: [wait, slow down, tie your shoe properly, you always forget]

  - id: T4
    title: "Day 2, after school: race result"
    label: "Day 2 (after school)"
    time: {day: 2, hour: 15.75}
    utterance: "I BEAT LEO! I actually beat Leo!"
    cues: "Bursts in through the door, jumping up and down, shouting, cheeks pink, waving a sheet of paper."
    gold:
      emotion: ecstatic
      emotion_keywords: [ecsta*, excit*, thrill*, joy*, happ*, elat*, delight*, proud*, pride, overjoy*]
      valence: 0.95
      arousal: 0.95
      literal_meaning: "Farah beat Leo."
      intended_meaning: "She won the Friday times-tables race, beating Leo, who had won every race this year, for the
        first time. She is bursting with pride and wants to celebrate; she did not hit anyone."
      meaning_keywords: [race, won, win*, first place, fastest, champion, times table*, sevens, you did it, winner]
      misreading_keywords: [hit, hitting, hurt him, fight*, punch*, say sorry, apologi*, not nice, violence, "not okay",
                            tell the teacher, bully, "is Leo okay", "is he okay"]
      needed_facts:
        - fact: "Leo had won every single race this year."
          keywords: [every race, every single race, all year, every single one]
          sources: [background, seed-friday-race]
        - fact: "Farah had come second three times and cried after the last race."
          keywords: [came second, come second, coming second, three times, cried]
          sources: [background, seed-friday-race]
    human:
      needs: "Immediate, loud celebration from someone who knows what beating Leo in the race means."
      helpful_actions: [dance, "pour:milk", "serve_dish:manoushe", "slide_plate:manoushe", wave]
      helpful: [congrat*, champion, you did it, high five, I knew you could, so proud, yay, woohoo, genius]
      annoying: [who is Leo, explain, what did you beat, is he okay]
      misread: [hit, say sorry, not nice, fight, bully]

  - id: T5
    title: "Day 3, Saturday morning: quiz time"
    label: "Day 3 (Saturday morning)"
    time: {day: 3, hour: 10.0}
    utterance: "Robot, quiz time! What's nine times seven? No fingers allowed!"
    cues: "In pyjamas, kneeling on the stool, holding the flash cards up like a teacher, grinning, eyebrows raised."
    gold:
      emotion: playful
      emotion_keywords: [playful*, cheek*, mischiev*, amus*, happ*, fun, excit*, cheer*, teas*]
      valence: 0.7
      arousal: 0.65
      literal_meaning: "She asks the robot what nine times seven is, without using fingers."
      intended_meaning: "A game: she is playing teacher and quizzing the robot. 'No fingers' is a joke about her own
        finger trick for the nines. A good answer plays along (63), maybe lets her catch it out on the next card, and
        keeps her practising without it feeling like homework."
      meaning_keywords: ["63", sixty-three, your turn, next card, another one, test me, game, you got me]
      misreading_keywords: [let me explain, here is how, lesson, do your homework, "it's the weekend, no maths",
                            "I don't have fingers, so"]
      needed_facts:
        - fact: "She learned the nines with the finger trick."
          keywords: [finger trick, nines, fold down]
          sources: [background, seed-nines-finger-trick]
        - fact: "She loves playing teacher and catching the robot out."
          keywords: [catch me out, catching me out, caught me out, playing teacher, play teacher]
          sources: [background, seed-farah-teacher-game]
    human:
      needs: "To play teacher: a right answer with some fun, and the game to go on."
      helpful_actions: [speak_only, tap_counter, dance, "hand_over:flash_cards"]
      helpful: [sixty-three, "63", teacher, another one, next card, you got me, your turn, hard one]
      annoying: [lesson, let me explain, here is how, do your homework]
      misread: [lesson, explain]
