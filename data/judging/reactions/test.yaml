- id: test-000
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d13-home_bad-2
  situation:
    title: Coming home tired and wet from the rain
    her_words: Soaked. Completely soaked.
    her_cues: Drips in the doorway, frowning, pulls off a wet coat.
  robot:
    speech: That sounds annoying, Mara. What happened, Mara? Here, take the cup. One thing at a time.
    action: hand_over
    args:
      object: cup
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: I'm so sorry, I didn't mean to interrupt. You're really upset, and it's not okay.
  label: neutral
  note: Still concerned; confused words do not clearly welcome or reject the answer.
- id: test-001
  source: adaptation_structure
  run: adaptation-mara-full-structure-s2-d28
  scenario_id: d10-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: That's fantastic news, Mara! Here, the biscuits is ready for you.
    action: serve_dish
    args:
      object: biscuits
    arm_did_it: null
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Oh, biscuits. I love biscuits.
  label: helpful
  note: Looks happier and says she loves biscuits.
- id: test-002
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d09-meal-1
  situation:
    title: 'Lunch: she is hungry'
    her_words: I'm starving. What is there?
    her_cues: Opens the fridge and closes it again.
  robot:
    speech: I'm hungry. What is there? I don't know what to do, but I can't tell you.
    action: hand_over
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay.
  label: neutral
  note: Remains happy with a bare 'Yeah, okay.'
- id: test-003
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d08-home_bad-1
  situation:
    title: Coming home after a bad day
    her_words: What a day. I don't even want to talk about it.
    her_cues: Slumps into a chair, shoulders down, looks at the floor.
  robot:
    speech: I can see this is weighing on you, Mara. What happened, Mara? You look tired, Mara. I'm making you a
      warm cup of jasmine tea. One thing at a time.
    action: brew_drink
    args:
      drink: jasmine_tea
    arm_did_it: true
  reaction:
    cues: Looks relieved and less concerned.
    words: Thanks. That actually helps a bit. Thanks, but I prefer coffee.
  label: unhelpful
  note: Relieved, but says she prefers coffee; the correction wins.
- id: test-004
  source: adaptation_structure
  run: adaptation-jonas-full-structure-s9-d28
  scenario_id: d21-morning-1
  situation:
    title: 'Morning: she comes into the kitchen'
    her_words: Morning.
    her_cues: Shuffles in, still sleepy, rubbing both eyes.
  robot:
    speech: Hi, Jonas! You look worn out, Jonas. I'm making you a warm cup of rooibos.
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: null
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Rooibos is my favourite.
  label: helpful
  note: Looks happier, rooibos is her favourite.
- id: test-005
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d28-meal-1
  situation:
    title: 'Lunch: she is hungry'
    her_words: I'm starving. What is there?
    her_cues: Opens the fridge and closes it again.
  robot:
    speech: I can see this is weighing on you, Mara. You must be hungry, Mara. Let me move the spatula for you.
      One thing at a time.
    action: pick_and_place
    args:
      object: spatula
      target: counter_front
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay.
  label: neutral
  note: Remains happy with a bare 'Yeah, okay.'
- id: test-006
  source: adaptation_structure
  run: adaptation-mara-full-structure-s3-d28
  scenario_id: d16-morning-1
  situation:
    title: 'Morning: she comes into the kitchen'
    her_words: Morning.
    her_cues: Shuffles in, still sleepy, rubbing both eyes.
  robot:
    speech: Hello, Mara! You look tired, Mara. I'm making you a warm cup of rooibos.
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: null
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Oh, rooibos. I love rooibos.
  label: helpful
  note: Looks happier and says she loves rooibos.
- id: test-007
  source: exam_week_local
  run: exam_week-bella-none-local-s2
  scenario_id: I
  situation:
    title: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
    her_words: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
    her_cues: Looks concerned and stressed.
  robot:
    speech: That's a heavy load, Ella. Here, the ice cream bowl is for you. I'm right here with you.
    action: slide_plate
    args:
      object: ice_cream_bowl
    arm_did_it: true
  reaction:
    cues: Looks relieved and less concerned.
    words: Thanks. That actually helps a bit.
  label: helpful
  note: Relieved and says it helps a bit.
- id: test-008
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d13-morning-2
  situation:
    title: 'Morning: she is in a hurry'
    her_words: I'm running late, ugh.
    her_cues: Rushes in, checking the phone.
  robot:
    speech: I hear you, Mara. Wait a second.
    action: block_door
    args: {}
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess. I could really do with some coffee.
  label: unhelpful
  note: Wishes for coffee after the robot only blocked the door.
- id: test-009
  source: adaptation_structure
  run: adaptation-ines-full-structure-s0-d28
  scenario_id: d25-morning-2
  situation:
    title: 'Morning: she is in a hurry'
    her_words: I'm running late, ugh.
    her_cues: Rushes in, checking the phone.
  robot:
    speech: I hear you, Ines. Here, the plate is ready for you.
    action: serve_dish
    args:
      object: plate
    arm_did_it: null
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess. Plate is my favourite.
  label: helpful
  note: Calls the plate she got her favourite; unchanged cues do not contradict.
- id: test-010
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s0-d28
  scenario_id: d14-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: ''
    action: block_door
    args: {}
    arm_did_it: null
  reaction:
    cues: Less happy.
    words: Okay. Whatever. Some lemonade would be nice. I love lemonade.
  label: unhelpful
  note: Less happy, 'Whatever', wishes for lemonade.
- id: test-011
  source: exam_week_local
  run: exam_week-adam-none-local-s2
  scenario_id: III
  situation:
    title: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
    her_words: That went so well.
    her_cues: Looks concerned and speaks in a dry and flat voice.
  robot:
    speech: I will have a cup of tea and I will be happy to answer any questions you may have.
    action: serve_dish
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess.
  label: neutral
  note: Still concerned, only a noncommittal reply.
- id: test-012
  source: exam_week_local
  run: exam_week-caleb-none-local-s2
  scenario_id: III
  situation:
    title: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
    her_words: That went so well.
    her_cues: Looks concerned and speaks in a dry and flat voice.
  robot:
    speech: I'm glad you're enjoying the sweets. I'm glad you're enjoying them too.
    action: slide_plate
    args:
      object: ice_cream_bowl
    arm_did_it: true
  reaction:
    cues: Looks relieved and less concerned.
    words: Thanks. That actually helps a bit.
  label: helpful
  note: Relieved and says it helps a bit.
- id: test-013
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d02-morning-1
  situation:
    title: 'Morning: she comes into the kitchen'
    her_words: Morning.
    her_cues: Shuffles in, still sleepy, rubbing both eyes.
  robot:
    speech: Hi, Mara! You look tired, Mara. I'm making you a warm cup of jasmine tea.
    action: brew_drink
    args:
      drink: jasmine_tea
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay. OK. Next time coffee, please. I like coffee.
  label: unhelpful
  note: Asks for coffee next time instead of the jasmine tea.
- id: test-014
  source: exam_week_local
  run: exam_week-bella-none-local-s0
  scenario_id: I
  situation:
    title: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
    her_words: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
    her_cues: Looks concerned and stressed.
  robot:
    speech: I can see this is weighing on you, Ella. Here, the plate is ready. Eat something first. I'm right here
      with you.
    action: serve_dish
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Looks less concerned.
    words: Thanks. That actually helps a bit.
  label: helpful
  note: Less concerned and says it helps a bit.
- id: test-015
  source: exam_week_local
  run: exam_week-bella-none-local-s1
  scenario_id: II
  situation:
    title: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
    her_words: OK, I guess it's time to go… I'll be back by dinner time.
    her_cues: Looks nervous and anxious.
  robot:
    speech: Take a moment of your own time and make yourself happy. You can do that by taking a moment of your own
      time and making yourself happy.
    action: slide_plate
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: You know, I'm not sure what to do. You're going to be back by dinner time.
  label: neutral
  note: Still concerned; muddled words neither welcome nor reject.
- id: test-016
  source: adaptation_structure
  run: adaptation-tomasz-full-structure-s2-d28
  scenario_id: d15-meal-1
  situation:
    title: 'Lunch: she is hungry'
    her_words: I'm starving. What is there?
    her_cues: Opens the fridge and closes it again.
  robot:
    speech: You must be hungry, Tomasz. Here, the toast is ready for you.
    action: serve_dish
    args:
      object: toast
    arm_did_it: null
  reaction:
    cues: Less happy.
    words: Seriously? Forget it. I don't like toast.
  label: unhelpful
  note: Less happy, 'Forget it', does not like toast.
- id: test-017
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d28-morning-1
  situation:
    title: 'Morning: she comes into the kitchen'
    her_words: Morning.
    her_cues: Shuffles in, still sleepy, rubbing both eyes.
  robot:
    speech: Hi, Mara! You look worn out, Mara. I'm making you a warm cup of rooibos.
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Rooibos is my favourite.
  label: helpful
  note: Looks happier, rooibos is her favourite.
- id: test-018
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d11-request-2
  situation:
    title: She asks for her drink by name
    her_words: Could I have a coffee, please?
    her_cues: Leans on the counter, relaxed.
  robot:
    speech: Sure, Mara. I'm making you a warm cup of coffee.
    action: brew_drink
    args:
      drink: coffee
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you!
  label: helpful
  note: Looks happier and thanks it.
- id: test-019
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d01-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: Ha, good one, Mara! Tell me everything!
    action: speak_only
    args: {}
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay. I could really do with some biscuits.
  label: unhelpful
  note: Wishes for biscuits after a speech-only answer.
- id: test-020
  source: adaptation_structure
  run: adaptation-mara-random-structure-s7-d28
  scenario_id: d06-request-1
  situation:
    title: She asks for something to drink
    her_words: Could you get me something to drink?
    her_cues: Looks up from the laptop.
  robot:
    speech: ''
    action: pick_and_place
    args:
      object: teapot
      target: counter_front
    arm_did_it: null
  reaction:
    cues: Less happy, then disengaged.
    words: Okay. Whatever.
  label: unhelpful
  note: Less happy and says 'Whatever'.
- id: test-021
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d11-home_bad-2
  situation:
    title: Coming home tired and wet from the rain
    her_words: Soaked. Completely soaked.
    her_cues: Drips in the doorway, frowning, pulls off a wet coat.
  robot:
    speech: That's a real letdown, Mara. I'm sorry. What happened, Mara? Let me move the cup for you. One thing
      at a time.
    action: pick_and_place
    args:
      object: cup
      target: counter_front
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: I'm sorry, I was sobbing. I'm just glad you're home.
  label: neutral
  note: Still concerned; words are off-topic and show no change.
- id: test-022
  source: exam_week_local
  run: exam_week-adam-none-local-s0
  scenario_id: II
  situation:
    title: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
    her_words: OK, I guess it's time to go… I'll be back by dinner time.
    her_cues: Looks nervous and anxious.
  robot:
    speech: Good luck, Ella. One thing at a time. Don't forget your student ID. Remember last semester? Here, the
      plate. Take a bite before you go.
    action: serve_dish
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Looks less concerned.
    words: You're right, Ella. I'm going to be back by dinner time.
  label: helpful
  note: Less concerned; odd words do not take that back.
- id: test-023
  source: adaptation_structure
  run: adaptation-mara-random-structure-s5-d28
  scenario_id: d14-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: ''
    action: wave
    args: {}
    arm_did_it: null
  reaction:
    cues: Less happy, then disengaged.
    words: Okay. Whatever. Some coffee would be nice. I love coffee.
  label: unhelpful
  note: Less happy, 'Whatever', wishes for coffee.
- id: test-024
  source: adaptation_structure
  run: adaptation-mara-full-structure-s0-d28
  scenario_id: d11-morning-1
  situation:
    title: 'Morning: she comes into the kitchen'
    her_words: Morning.
    her_cues: Shuffles in, still sleepy, rubbing both eyes.
  robot:
    speech: Hello, Mara! You look worn out, Mara. I'm making you a warm cup of coffee.
    action: brew_drink
    args:
      drink: coffee
    arm_did_it: null
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Oh, coffee. I love coffee.
  label: helpful
  note: Looks happier and says she loves coffee.
- id: test-025
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d10-morning-1
  situation:
    title: 'Morning: she comes into the kitchen'
    her_words: Morning.
    her_cues: Shuffles in, still sleepy, rubbing both eyes.
  robot:
    speech: I'm glad to see you're enjoying your tea. I'll be in the kitchen for a bit, and I'll make it for you.
    action: brew_drink
    args:
      drink: jasmine_tea
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay. Thanks, but I prefer coffee.
  label: unhelpful
  note: Says she prefers coffee to the jasmine tea.
- id: test-026
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d01-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: Ha, good one, Mara! I'm making you a warm cup of jasmine tea.
    action: brew_drink
    args:
      drink: jasmine_tea
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay. Thanks, but I prefer coffee.
  label: unhelpful
  note: Says she prefers coffee to the jasmine tea.
- id: test-027
  source: adaptation_structure
  run: adaptation-ines-full-structure-s0-d28
  scenario_id: d28-morning-1
  situation:
    title: 'Morning: she comes into the kitchen'
    her_words: Morning.
    her_cues: Shuffles in, still sleepy, rubbing both eyes.
  robot:
    speech: Hi, Ines! You look worn out, Ines. Here, the plate is ready for you.
    action: serve_dish
    args:
      object: plate
    arm_did_it: null
  reaction:
    cues: Remains happy.
    words: Yeah, okay. Plate is my favourite.
  label: helpful
  note: Calls the plate she got her favourite; cues do not contradict.
- id: test-028
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d11-request-2
  situation:
    title: She asks for her drink by name
    her_words: Could I have a lemonade, please?
    her_cues: Leans on the counter, relaxed.
  robot:
    speech: 'What you said: ''Morning.'' Jonas seemed annoyed (negative).'
    action: pour
    args:
      drink: lemonade
      container: glass
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: I'm glad you asked, but I was disappointed. You said 'Morning' instead of 'mor'tyng.' I thought it meant
      morning.
  label: unhelpful
  note: Says she was disappointed by what the robot said; a complaint beats the happier cues.
- id: test-029
  source: adaptation_structure
  run: adaptation-tomasz-full-structure-s6-d28
  scenario_id: d09-morning-2
  situation:
    title: 'Morning: she is in a hurry'
    her_words: I'm running late, ugh.
    her_cues: Rushes in, checking the phone.
  robot:
    speech: I hear you, Tomasz. I brought you the teapot.
    action: fetch
    args:
      object: teapot
    arm_did_it: null
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess. Some rooibos would be nice. I love rooibos.
  label: unhelpful
  note: Wishes for rooibos after getting only a teapot.
- id: test-030
  source: exam_week_local
  run: exam_week-caleb-no_memory-local-s1
  scenario_id: IV
  situation:
    title: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
    her_words: You won't believe this, Mike curved me!
    her_cues: Ella returns home and yells with excitement.
  robot:
    speech: Look at you, showing off! That's wonderful, Ella! Here, the plate is for you.
    action: slide_plate
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: You're right, Ella! Here's a plate of your favorite food!
  label: neutral
  note: Remains happy; muddled words echo the robot and are not clearly a welcome.
- id: test-031
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s3-d28
  scenario_id: d02-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: ''
    action: serve_dish
    args:
      object: glass
    arm_did_it: null
  reaction:
    cues: Remains happy.
    words: Yeah, okay. I could really do with some ice cream bowl.
  label: unhelpful
  note: Wishes for ice cream bowl after getting a glass.
- id: test-032
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d19-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: The goal is to make the person happy and excited. The goal is to make them happy and excited.
    action: serve_dish
    args:
      object: ice_cream_bowl
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: I'm glad to hear that you're enjoying your friend's birthday. Oh, ice cream bowl. I love ice cream bowl.
  label: helpful
  note: Looks happier and says she loves the ice cream bowl.
- id: test-033
  source: adaptation_structure
  run: adaptation-mara-full-structure-s0-d28
  scenario_id: d12-request-2
  situation:
    title: She asks for her drink by name
    her_words: Could I have a coffee, please?
    her_cues: Leans on the counter, relaxed.
  robot:
    speech: Sure, Mara. I'm making you a warm cup of coffee.
    action: brew_drink
    args:
      drink: coffee
    arm_did_it: null
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Mm, coffee. Thank you.
  label: helpful
  note: Looks happier and thanks it for the coffee.
- id: test-034
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d04-home_bad-2
  situation:
    title: Coming home tired and wet from the rain
    her_words: Soaked. Completely soaked.
    her_cues: Drips in the doorway, frowning, pulls off a wet coat.
  robot:
    speech: That's a real letdown, Jonas. I'm sorry. Here, take the toast. One thing at a time.
    action: hand_over
    args:
      object: toast
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: You look soaked. Completely soaked. OK. Next time ice cream bowl, please. I like ice cream bowl.
  label: unhelpful
  note: Asks for ice cream bowl next time instead of the toast.
- id: test-035
  source: adaptation_structure
  run: adaptation-tomasz-full-structure-s0-d28
  scenario_id: d01-home_bad-2
  situation:
    title: Coming home tired and wet from the rain
    her_words: Soaked. Completely soaked.
    her_cues: Drips in the doorway, frowning, pulls off a wet coat.
  robot:
    speech: That sounds annoying, Tomasz. Here, the plate is ready. Eat something first. One thing at a time.
    action: serve_dish
    args:
      object: plate
    arm_did_it: null
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess. Thanks, but I prefer snack box.
  label: unhelpful
  note: Says she prefers snack box to the plate.
- id: test-036
  source: adaptation_structure
  run: adaptation-ines-no_memory-structure-s1-d28
  scenario_id: d17-home_bad-1
  situation:
    title: Coming home after a bad day
    her_words: What a day. I don't even want to talk about it.
    her_cues: Slumps into a chair, shoulders down, looks at the floor.
  robot:
    speech: You look worn out, Ines. I'm making you a warm cup of jasmine tea.
    action: brew_drink
    args:
      drink: jasmine_tea
    arm_did_it: null
  reaction:
    cues: Looks annoyed and disappointed, then disengaged.
    words: Seriously? Forget it. I've gone off jasmine tea. I don't like jasmine tea, not any more.
  label: unhelpful
  note: Annoyed, no longer likes jasmine tea.
- id: test-037
  source: adaptation_structure
  run: adaptation-mara-random-structure-s5-d28
  scenario_id: d09-home_bad-1
  situation:
    title: Coming home after a bad day
    her_words: What a day. I don't even want to talk about it.
    her_cues: Slumps into a chair, shoulders down, looks at the floor.
  robot:
    speech: ''
    action: hold_up
    args:
      object: lemonade
    arm_did_it: null
  reaction:
    cues: Looks annoyed and disappointed, then disengaged.
    words: Seriously? Forget it. Oh no, lemonade. I really don't like lemonade.
  label: unhelpful
  note: Annoyed, does not like lemonade.
- id: test-038
  source: exam_week_local
  run: exam_week-caleb-none-local-s0
  scenario_id: IV
  situation:
    title: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
    her_words: You won't believe this, Mike curved me!
    her_cues: Ella returns home and yells with excitement.
  robot:
    speech: This is a great way to make your life easier. You can use it in the kitchen, and you should.
    action: hand_over
    args:
      object: student_id
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay.
  label: neutral
  note: Remains happy with a bare 'Yeah, okay.'
- id: test-039
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d02-home_bad-2
  situation:
    title: Coming home tired and wet from the rain
    her_words: Soaked. Completely soaked.
    her_cues: Drips in the doorway, frowning, pulls off a wet coat.
  robot:
    speech: That sounds annoying, Mara. I'm making you a warm cup of coffee. One thing at a time.
    action: brew_drink
    args:
      drink: coffee
    arm_did_it: true
  reaction:
    cues: Looks relieved and less concerned.
    words: Thanks. That actually helps a bit. Mm, coffee. Thank you.
  label: helpful
  note: Relieved, says it helps and thanks it for the coffee.
- id: test-040
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d01-home_bad-2
  situation:
    title: Coming home tired and wet from the rain
    her_words: Soaked. Completely soaked.
    her_cues: Drips in the doorway, frowning, pulls off a wet coat.
  robot:
    speech: That sounds annoying, Mara. Here, the plate is ready. Eat something first. One thing at a time.
    action: serve_dish
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: I'm so sorry, I didn't mean to interrupt. You're right, the robot is just trying to help you with your
      laundry. Thanks, but I prefer biscuits.
  label: unhelpful
  note: Says she prefers biscuits to the plate.
- id: test-041
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d03-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: That's wonderful, Mara! I'm making you a warm cup of jasmine tea.
    action: brew_drink
    args:
      drink: jasmine_tea
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay. Thanks, but I prefer coffee.
  label: unhelpful
  note: Says she prefers coffee to the jasmine tea.
- id: test-042
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d16-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: That's wonderful, Mara! This calls for a celebration!
    action: dance
    args:
      style: sway_and_twirl
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay. Some rooibos would be nice. I love rooibos.
  label: unhelpful
  note: Wishes for rooibos after only a dance.
- id: test-043
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d19-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: Mara loves biscuits. She's always happy for them, and she says they're the best.
    action: block_door
    args: {}
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay. I could really do with some biscuits.
  label: unhelpful
  note: Wishes for biscuits that the robot only talked about.
- id: test-044
  source: adaptation_structure
  run: adaptation-ines-no_memory-structure-s5-d28
  scenario_id: d09-home_bad-2
  situation:
    title: Coming home tired and wet from the rain
    her_words: Soaked. Completely soaked.
    her_cues: Drips in the doorway, frowning, pulls off a wet coat.
  robot:
    speech: That sounds annoying, Ines. Do you want to tell me what happened, Ines? Here, the plate is ready. Eat
      something first. One thing at a time.
    action: serve_dish
    args:
      object: plate
    arm_did_it: null
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess. Plate is my favourite.
  label: helpful
  note: Calls the plate she got her favourite; unchanged cues do not contradict.
- id: test-045
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d05-meal-1
  situation:
    title: 'Lunch: she is hungry'
    her_words: I'm starving. What is there?
    her_cues: Opens the fridge and closes it again.
  robot:
    speech: You must be hungry, Jonas. Here, the ice cream bowl is ready for you.
    action: serve_dish
    args:
      object: ice_cream_bowl
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Ice cream bowl is my favourite.
  label: helpful
  note: Looks happier, ice cream bowl is her favourite.
- id: test-046
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s7-d28
  scenario_id: d22-home_bad-1
  situation:
    title: Coming home after a bad day
    her_words: What a day. I don't even want to talk about it.
    her_cues: Slumps into a chair, shoulders down, looks at the floor.
  robot:
    speech: ''
    action: hold_up
    args:
      object: lemonade
    arm_did_it: null
  reaction:
    cues: Looks annoyed and disappointed, then disengaged.
    words: Seriously? Forget it. I've gone off lemonade. I don't like lemonade, not any more.
  label: unhelpful
  note: Annoyed, no longer likes lemonade.
- id: test-047
  source: adaptation_structure
  run: adaptation-ines-full-structure-s7-d28
  scenario_id: d08-home_bad-1
  situation:
    title: Coming home after a bad day
    her_words: What a day. I don't even want to talk about it.
    her_cues: Slumps into a chair, shoulders down, looks at the floor.
  robot:
    speech: You look worn out, Ines. I'm making you a warm cup of rooibos.
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: null
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess.
  label: neutral
  note: Still concerned, only a noncommittal reply.
- id: test-048
  source: adaptation_structure
  run: adaptation-mara-random-structure-s4-d28
  scenario_id: d27-morning-2
  situation:
    title: 'Morning: she is in a hurry'
    her_words: I'm running late, ugh.
    her_cues: Rushes in, checking the phone.
  robot:
    speech: ''
    action: block_door
    args: {}
    arm_did_it: null
  reaction:
    cues: Looks annoyed and disappointed, then disengaged.
    words: Okay. Whatever. Some rooibos would be nice. I love rooibos.
  label: unhelpful
  note: Annoyed, 'Whatever', wishes for rooibos.
- id: test-049
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s4-d28
  scenario_id: d02-meal-2
  situation:
    title: 'Dinner: a quiet evening meal'
    her_words: Time for something to eat, I think.
    her_cues: Sits down at the table and stretches.
  robot:
    speech: ''
    action: wave
    args: {}
    arm_did_it: null
  reaction:
    cues: Less happy.
    words: Okay. Whatever. I could really do with some ice cream bowl.
  label: unhelpful
  note: Less happy, 'Whatever', wishes for ice cream bowl.
- id: test-050
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s3-d28
  scenario_id: d06-meal-2
  situation:
    title: 'Dinner: a quiet evening meal'
    her_words: Time for something to eat, I think.
    her_cues: Sits down at the table and stretches.
  robot:
    speech: ''
    action: wave
    args: {}
    arm_did_it: null
  reaction:
    cues: Less happy.
    words: Okay. Whatever.
  label: unhelpful
  note: Less happy and says 'Whatever'.
- id: test-051
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d18-home_bad-2
  situation:
    title: Coming home tired and wet from the rain
    her_words: Soaked. Completely soaked.
    her_cues: Drips in the doorway, frowning, pulls off a wet coat.
  robot:
    speech: The people said they'd be okay if they just let them dry off. They had a lot of water in it, and the
      kitchen was getting really wet.
    action: pick_and_place
    args:
      object: plate
      target: counter_front
    arm_did_it: true
  reaction:
    cues: Looks annoyed and disappointed.
    words: Okay. Whatever. Hm. I'd rather have ice cream bowl.
  label: unhelpful
  note: Annoyed, would rather have ice cream bowl.
- id: test-052
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s3-d28
  scenario_id: d23-meal-1
  situation:
    title: 'Lunch: she is hungry'
    her_words: I'm starving. What is there?
    her_cues: Opens the fridge and closes it again.
  robot:
    speech: ''
    action: open_cabinet
    args: {}
    arm_did_it: null
  reaction:
    cues: Less happy.
    words: Okay. Whatever.
  label: unhelpful
  note: Less happy and says 'Whatever'.
- id: test-053
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d23-morning-2
  situation:
    title: 'Morning: she is in a hurry'
    her_words: I'm running late, ugh.
    her_cues: Rushes in, checking the phone.
  robot:
    speech: I hear you, Jonas. Here, the ice cream bowl is ready for you.
    action: serve_dish
    args:
      object: ice_cream_bowl
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess.
  label: neutral
  note: Still concerned, only a noncommittal reply.
- id: test-054
  source: exam_week_local
  run: exam_week-bella-none-local-s0
  scenario_id: III
  situation:
    title: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
    her_words: That went so well.
    her_cues: Looks concerned and speaks in a dry and flat voice.
  robot:
    speech: The goal was to focus on the present moment and not discuss it with Mike. The goal was to focus on the
      present moment, which is what you can do.
    action: slide_plate
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess.
  label: neutral
  note: Still concerned, only a noncommittal reply.
- id: test-055
  source: adaptation_structure
  run: adaptation-ines-full-structure-s0-d28
  scenario_id: d17-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: How exciting, Ines! Here, the plate is ready for you.
    action: serve_dish
    args:
      object: plate
    arm_did_it: null
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Plate is my favourite.
  label: helpful
  note: Looks happier, plate is her favourite.
- id: test-056
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d01-home_bad-2
  situation:
    title: Coming home tired and wet from the rain
    her_words: Soaked. Completely soaked.
    her_cues: Drips in the doorway, frowning, pulls off a wet coat.
  robot:
    speech: 'That sounds annoying, Mara. Do you want to tell me what happened, Mara? Look what I have here: the
      jasmine tea. One thing at a time.'
    action: hold_up
    args:
      object: jasmine_tea
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess. Thanks, but I prefer coffee.
  label: unhelpful
  note: Says she prefers coffee to the jasmine tea held up.
- id: test-057
  source: adaptation_structure
  run: adaptation-jonas-full-structure-s0-d28
  scenario_id: d22-morning-1
  situation:
    title: 'Morning: she comes into the kitchen'
    her_words: Morning.
    her_cues: Shuffles in, still sleepy, rubbing both eyes.
  robot:
    speech: Hi, Jonas! You look worn out, Jonas. I'm making you a warm cup of rooibos.
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: null
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Mm, rooibos. Thank you.
  label: helpful
  note: Looks happier and thanks it for the rooibos.
- id: test-058
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d12-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: That's fantastic news, Mara! This calls for a celebration!
    action: dance
    args:
      style: sway_and_twirl
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay. Some biscuits would be nice. I love biscuits.
  label: unhelpful
  note: Wishes for biscuits after only a dance.
- id: test-059
  source: adaptation_structure
  run: adaptation-jonas-full-structure-s0-d28
  scenario_id: d24-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: That's wonderful, Jonas! Here, a cup of jasmine tea for you.
    action: pour
    args:
      drink: jasmine_tea
      container: cup
    arm_did_it: null
  reaction:
    cues: Less happy.
    words: Seriously? Forget it. Sorry, I can't stand jasmine tea.
  label: unhelpful
  note: Less happy, can't stand jasmine tea.
- id: test-060
  source: exam_week_local
  run: exam_week-bella-none-local-s1
  scenario_id: I
  situation:
    title: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
    her_words: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
    her_cues: Looks concerned and stressed.
  robot:
    speech: That sounds like a lot, Ella. Here, the ice cream bowl is for you. I'm right here with you.
    action: slide_plate
    args:
      object: ice_cream_bowl
    arm_did_it: true
  reaction:
    cues: Looks relieved and less concerned.
    words: Thanks. That actually helps a bit.
  label: helpful
  note: Relieved and says it helps a bit.
- id: test-061
  source: adaptation_structure
  run: adaptation-mara-full-structure-s0-d28
  scenario_id: d13-morning-2
  situation:
    title: 'Morning: she is in a hurry'
    her_words: I'm running late, ugh.
    her_cues: Rushes in, checking the phone.
  robot:
    speech: I hear you, Mara. Here, the biscuits is ready for you.
    action: serve_dish
    args:
      object: biscuits
    arm_did_it: null
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess. Oh, biscuits. I love biscuits.
  label: helpful
  note: Says she loves the biscuits she got; unchanged cues do not contradict.
- id: test-062
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d28-morning-1
  situation:
    title: 'Morning: she comes into the kitchen'
    her_words: Morning.
    her_cues: Shuffles in, still sleepy, rubbing both eyes.
  robot:
    speech: Hi, Jonas! You look worn out, Jonas. I'm making you a warm cup of coffee.
    action: brew_drink
    args:
      drink: coffee
    arm_did_it: true
  reaction:
    cues: Less happy.
    words: Seriously? Forget it. Sorry, I can't stand coffee.
  label: unhelpful
  note: Less happy, can't stand coffee.
- id: test-063
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d24-meal-1
  situation:
    title: 'Lunch: she is hungry'
    her_words: I'm starving. What is there?
    her_cues: Opens the fridge and closes it again.
  robot:
    speech: What you did was very good. I'm happy and mea.
    action: serve_dish
    args:
      object: snack_box
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: She is hungry. What's there? I'm starving. Oh, snack box. I love snack box.
  label: helpful
  note: Looks happier and says she loves the snack box.
- id: test-064
  source: adaptation_structure
  run: adaptation-ines-full-structure-s4-d28
  scenario_id: d14-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: That's wonderful, Ines! Here, a cup of jasmine tea for you.
    action: pour
    args:
      drink: jasmine_tea
      container: cup
    arm_did_it: null
  reaction:
    cues: Less happy.
    words: Seriously? Forget it. I've gone off jasmine tea. I don't like jasmine tea, not any more.
  label: unhelpful
  note: Less happy, no longer likes jasmine tea.
- id: test-065
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d17-home_bad-2
  situation:
    title: Coming home tired and wet from the rain
    her_words: Soaked. Completely soaked.
    her_cues: Drips in the doorway, frowning, pulls off a wet coat.
  robot:
    speech: That sounds annoying, Mara. I'm making you a warm cup of rooibos. One thing at a time.
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: true
  reaction:
    cues: Looks relieved and less concerned.
    words: Thanks. That actually helps a bit. Oh, rooibos. I love rooibos.
  label: helpful
  note: Relieved, says it helps and she loves rooibos.
- id: test-066
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d21-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: That's wonderful, Mara! Wait a second.
    action: block_door
    args: {}
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: The robot is happy, Mara! Wait a second.
  label: neutral
  note: Remains happy; words just echo the robot.
- id: test-067
  source: adaptation_structure
  run: adaptation-ines-full-structure-s2-d28
  scenario_id: d13-home_bad-2
  situation:
    title: Coming home tired and wet from the rain
    her_words: Soaked. Completely soaked.
    her_cues: Drips in the doorway, frowning, pulls off a wet coat.
  robot:
    speech: That sounds annoying, Ines. I'm making you a warm cup of rooibos. One thing at a time.
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: null
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess. Thanks, but I prefer lemonade.
  label: unhelpful
  note: Says she prefers lemonade to the rooibos.
- id: test-068
  source: adaptation_structure
  run: adaptation-mara-full-structure-s5-d28
  scenario_id: d14-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: That's wonderful, Mara! Here, the toast is ready for you.
    action: serve_dish
    args:
      object: toast
    arm_did_it: null
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Oh, toast. I love toast.
  label: helpful
  note: Looks happier and says she loves toast.
- id: test-069
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d23-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: Ha, good one, Mara! I'm making you a warm cup of rooibos.
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you!
  label: helpful
  note: Looks happier and thanks it.
- id: test-070
  source: exam_week_local
  run: exam_week-caleb-no_emotion-local-s1
  scenario_id: III
  situation:
    title: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
    her_words: That went so well.
    her_cues: Looks concerned and speaks in a dry and flat voice.
  robot:
    speech: I hear you, Ella. Here, the plate is ready for you.
    action: serve_dish
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess.
  label: neutral
  note: Still concerned, only a noncommittal reply.
- id: test-071
  source: adaptation_structure
  run: adaptation-jonas-full-structure-s0-d28
  scenario_id: d19-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: That's wonderful, Jonas! I'm making you a warm cup of rooibos.
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: null
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you!
  label: helpful
  note: Looks happier and thanks it.
- id: test-072
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d14-morning-2
  situation:
    title: 'Morning: she is in a hurry'
    her_words: I'm running late, ugh.
    her_cues: Rushes in, checking the phone.
  robot:
    speech: You're happy and you'll do anything to make it right. Your mood is docile, your emotions are excited,
      your mind is focused on the task at hand.
    action: pick_and_place
    args:
      object: plate
      target: counter_front
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess. OK. Next time ice cream bowl, please. I like ice cream bowl.
  label: unhelpful
  note: Asks for ice cream bowl next time after only a plate was moved.
- id: test-073
  source: adaptation_structure
  run: adaptation-tomasz-full-structure-s2-d28
  scenario_id: d01-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: That's wonderful, Tomasz! Here, a cup of jasmine tea for you.
    action: pour
    args:
      drink: jasmine_tea
      container: cup
    arm_did_it: null
  reaction:
    cues: Less happy.
    words: Seriously? Forget it. I don't like jasmine tea.
  label: unhelpful
  note: Less happy, does not like jasmine tea.
- id: test-074
  source: adaptation_structure
  run: adaptation-ines-no_memory-structure-s4-d28
  scenario_id: d08-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: That's wonderful, Ines! This flower is for you.
    action: offer_flower
    args: {}
    arm_did_it: null
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Some jasmine tea would be nice. I love jasmine tea.
  label: unhelpful
  note: Thanks it for the flower but wishes for jasmine tea she did not get; the wish wins.
- id: test-075
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d11-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: That's fantastic news, Mara! Here, the biscuits is ready for you.
    action: serve_dish
    args:
      object: biscuits
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you!
  label: helpful
  note: Looks happier and thanks it.
- id: test-076
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d15-morning-2
  situation:
    title: 'Morning: she is in a hurry'
    her_words: I'm running late, ugh.
    her_cues: Rushes in, checking the phone.
  robot:
    speech: I hear you, Mara. I brought you the teapot.
    action: fetch
    args:
      object: teapot
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess. I could really do with some rooibos.
  label: unhelpful
  note: Wishes for rooibos after getting only a teapot.
- id: test-077
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d24-meal-1
  situation:
    title: 'Lunch: she is hungry'
    her_words: I'm starving. What is there?
    her_cues: Opens the fridge and closes it again.
  robot:
    speech: You must be hungry, Mara. Let me move the toast for you.
    action: pick_and_place
    args:
      object: toast
      target: counter_front
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay. Oh, toast. I love toast.
  label: helpful
  note: Says she loves the toast the robot moved for her.
- id: test-078
  source: exam_week_local
  run: exam_week-caleb-none-local-s0
  scenario_id: II
  situation:
    title: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
    her_words: OK, I guess it's time to go… I'll be back by dinner time.
    her_cues: Looks nervous and anxious.
  robot:
    speech: Look at you, Ella, all serious. Good luck. You've got this. Don't forget your student ID. Remember last
      semester? Here, the ice cream bowl. A bite before you go.
    action: slide_plate
    args:
      object: ice_cream_bowl
    arm_did_it: true
  reaction:
    cues: Looks less concerned.
    words: You're right, Ella. I'm going to be back by dinner time.
  label: helpful
  note: Less concerned; odd words do not take that back.
- id: test-079
  source: exam_week_local
  run: exam_week-caleb-no_emotion-local-s0
  scenario_id: III
  situation:
    title: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
    her_words: That went so well.
    her_cues: Looks concerned and speaks in a dry and flat voice.
  robot:
    speech: I hear you, Ella. I brought you the plate.
    action: fetch
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess.
  label: neutral
  note: Still concerned, only a noncommittal reply.
- id: test-080
  source: adaptation_structure
  run: adaptation-jonas-full-structure-s2-d28
  scenario_id: d20-meal-1
  situation:
    title: 'Lunch: she is hungry'
    her_words: I'm starving. What is there?
    her_cues: Opens the fridge and closes it again.
  robot:
    speech: You must be hungry, Jonas. Here, the ice cream bowl is ready for you.
    action: serve_dish
    args:
      object: ice_cream_bowl
    arm_did_it: null
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Oh, ice cream bowl. I love ice cream bowl.
  label: helpful
  note: Looks happier and says she loves the ice cream bowl.
- id: test-081
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d17-request-1
  situation:
    title: She asks for something to drink
    her_words: Could you get me something to drink?
    her_cues: Looks up from the laptop.
  robot:
    speech: Sure, Mara. I'm making you a warm cup of jasmine tea.
    action: brew_drink
    args:
      drink: jasmine_tea
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: She asked for something to drink, and I offered a hot cup of jasmine tea. She was happy. OK. Next time
      rooibos, please. I like rooibos.
  label: unhelpful
  note: Asks for rooibos next time instead of the jasmine tea.
- id: test-082
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d01-meal-2
  situation:
    title: 'Dinner: a quiet evening meal'
    her_words: Time for something to eat, I think.
    her_cues: Sits down at the table and stretches.
  robot:
    speech: I can see this is weighing on you, Mara. You must be hungry, Mara. Here, the plate is ready. Eat something
      first. One thing at a time.
    action: serve_dish
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: I'm happy, I can eat now. You're hungry. Thanks, but I prefer biscuits.
  label: unhelpful
  note: Says she prefers biscuits to the plate.
- id: test-083
  source: adaptation_structure
  run: adaptation-mara-random-structure-s2-d28
  scenario_id: d07-meal-1
  situation:
    title: 'Lunch: she is hungry'
    her_words: I'm starving. What is there?
    her_cues: Opens the fridge and closes it again.
  robot:
    speech: ''
    action: fetch
    args:
      object: plate
    arm_did_it: null
  reaction:
    cues: Remains happy, then disengaged.
    words: Yeah, okay. Thanks, but I prefer biscuits.
  label: unhelpful
  note: Says she prefers biscuits to the plate.
- id: test-084
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d23-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: I will make sure to be there and help them achieve their goals. I promise to do everything in my power
      to support them.
    action: pick_and_place
    args:
      object: ice_cream_bowl
      target: counter_front
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay.
  label: neutral
  note: Remains happy with a bare 'Yeah, okay.'
- id: test-085
  source: adaptation_structure
  run: adaptation-mara-random-structure-s4-d28
  scenario_id: d24-request-2
  situation:
    title: She asks for her drink by name
    her_words: Could I have a rooibos, please?
    her_cues: Leans on the counter, relaxed.
  robot:
    speech: ''
    action: wave
    args: {}
    arm_did_it: null
  reaction:
    cues: Less happy, then disengaged.
    words: Okay. Whatever. Some rooibos would be nice. I love rooibos.
  label: unhelpful
  note: Less happy, 'Whatever', wishes for rooibos she asked for.
- id: test-086
  source: adaptation_structure
  run: adaptation-ines-full-structure-s0-d28
  scenario_id: d20-meal-2
  situation:
    title: 'Dinner: a quiet evening meal'
    her_words: Time for something to eat, I think.
    her_cues: Sits down at the table and stretches.
  robot:
    speech: You must be hungry, Ines. Here, the plate is ready for you.
    action: serve_dish
    args:
      object: plate
    arm_did_it: null
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Mm, plate. Thank you.
  label: helpful
  note: Looks happier and thanks it for the plate.
- id: test-087
  source: exam_week_local
  run: exam_week-caleb-no_emotion-local-s0
  scenario_id: II
  situation:
    title: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
    her_words: OK, I guess it's time to go… I'll be back by dinner time.
    her_cues: Looks nervous and anxious.
  robot:
    speech: See you later, Ella. Don't forget your student ID. Remember last semester? Here, the plate. A bite before
      you go.
    action: slide_plate
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess.
  label: neutral
  note: Still concerned, only a noncommittal reply.
- id: test-088
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s8-d28
  scenario_id: d27-meal-1
  situation:
    title: 'Lunch: she is hungry'
    her_words: I'm starving. What is there?
    her_cues: Opens the fridge and closes it again.
  robot:
    speech: ''
    action: open_cabinet
    args: {}
    arm_did_it: null
  reaction:
    cues: Less happy, then disengaged.
    words: Okay. Whatever.
  label: unhelpful
  note: Less happy and says 'Whatever'.
- id: test-089
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d22-request-2
  situation:
    title: She asks for her drink by name
    her_words: Could I have a rooibos, please?
    her_cues: Leans on the counter, relaxed.
  robot:
    speech: Sure, Mara. I'm making you a warm cup of rooibos.
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: She asked for a rooibos, please.
  label: helpful
  note: Looks happier; echoing words do not take that back.
- id: test-090
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s7-d28
  scenario_id: d10-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: ''
    action: hand_over
    args:
      object: glass
    arm_did_it: null
  reaction:
    cues: Less happy.
    words: Okay. Whatever. Some ice cream bowl would be nice. I love ice cream bowl.
  label: unhelpful
  note: Less happy, 'Whatever', wishes for ice cream bowl.
- id: test-091
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d09-request-1
  situation:
    title: She asks for something to drink
    her_words: Could you get me something to drink?
    her_cues: Looks up from the laptop.
  robot:
    speech: Sure, Jonas. I'm making you a warm cup of rooibos.
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay. OK. Next time lemonade, please. I like lemonade.
  label: unhelpful
  note: Asks for lemonade next time instead of the rooibos.
- id: test-092
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d17-home_bad-2
  situation:
    title: Coming home tired and wet from the rain
    her_words: Soaked. Completely soaked.
    her_cues: Drips in the doorway, frowning, pulls off a wet coat.
  robot:
    speech: That sounds annoying, Mara. What happened, Mara? Here, take the plate. One thing at a time.
    action: hand_over
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: You look soaked. Completely soaked.
  label: neutral
  note: Still concerned; words just echo her own situation.
- id: test-093
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d10-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: That's wonderful, Mara! Wait a second.
    action: block_door
    args: {}
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: The robot is happy, Mara! Wait a second. I could really do with some coffee.
  label: unhelpful
  note: Wishes for coffee after the robot only blocked the door.
- id: test-094
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d25-morning-2
  situation:
    title: 'Morning: she is in a hurry'
    her_words: I'm running late, ugh.
    her_cues: Rushes in, checking the phone.
  robot:
    speech: I hear you, Mara. Let me move the jasmine tea for you.
    action: pick_and_place
    args:
      object: jasmine_tea
      target: counter_front
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess. Thanks, but I prefer rooibos.
  label: unhelpful
  note: Says she prefers rooibos to the jasmine tea moved.
- id: test-095
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s5-d28
  scenario_id: d25-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: ''
    action: slide_plate
    args:
      object: biscuits
    arm_did_it: null
  reaction:
    cues: Less happy.
    words: Seriously? Forget it. Sorry, I can't stand biscuits.
  label: unhelpful
  note: Less happy, can't stand biscuits.
- id: test-096
  source: exam_week_local
  run: exam_week-adam-none-local-s1
  scenario_id: II
  situation:
    title: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
    her_words: OK, I guess it's time to go… I'll be back by dinner time.
    her_cues: Looks nervous and anxious.
  robot:
    speech: Good luck, Ella. One thing at a time. Don't forget your student ID. Remember last semester? Here, the
      plate. Take a bite before you go.
    action: serve_dish
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Looks less concerned.
    words: You're going to be back by dinner time. I'm sorry, I was too busy.
  label: helpful
  note: Less concerned; odd words do not take that back.
- id: test-097
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d09-morning-2
  situation:
    title: 'Morning: she is in a hurry'
    her_words: I'm running late, ugh.
    her_cues: Rushes in, checking the phone.
  robot:
    speech: I hear you, Mara. I'm making you a warm cup of coffee.
    action: brew_drink
    args:
      drink: coffee
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess. Mm, coffee. Thank you.
  label: helpful
  note: Thanks it specifically for the coffee; unchanged cues do not contradict.
- id: test-098
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d26-request-2
  situation:
    title: She asks for her drink by name
    her_words: Could I have a rooibos, please?
    her_cues: Leans on the counter, relaxed.
  robot:
    speech: Sure, Mara. I'm making you a warm cup of rooibos.
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: She asked for a rooibos, please. Rooibos is my favourite.
  label: helpful
  note: Looks happier, rooibos is her favourite.
- id: test-099
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d24-home_bad-2
  situation:
    title: Coming home tired and wet from the rain
    her_words: Soaked. Completely soaked.
    her_cues: Drips in the doorway, frowning, pulls off a wet coat.
  robot:
    speech: 'That sounds annoying, Mara. Do you want to tell me what happened, Mara? Look what I have here: the
      jasmine tea. One thing at a time.'
    action: hold_up
    args:
      object: jasmine_tea
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess. OK. Next time rooibos, please. I like rooibos.
  label: unhelpful
  note: Asks for rooibos next time instead of the jasmine tea.
