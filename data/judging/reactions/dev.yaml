- id: dev-000
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d22-morning-2
  situation:
    title: 'Morning: she is in a hurry'
    her_words: I'm running late, ugh.
    her_cues: Rushes in, checking the phone.
  robot:
    speech: I hear you, Mara. Let me move the cup for you.
    action: pick_and_place
    args:
      object: cup
      target: counter_front
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess. I could really do with some rooibos.
  label: unhelpful
  note: Still concerned and wishes for rooibos after the robot only moved a cup.
- id: dev-001
  source: exam_week_local
  run: exam_week-caleb-no_memory-local-s2
  scenario_id: III
  situation:
    title: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
    her_words: That went so well.
    her_cues: Looks concerned and speaks in a dry and flat voice.
  robot:
    speech: I'm glad you're doing it right. I'm glad you're doing it well.
    action: slide_plate
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess.
  label: neutral
  note: Still concerned, only a noncommittal 'Yeah. I guess.'
- id: dev-002
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s7-d28
  scenario_id: d13-request-2
  situation:
    title: She asks for her drink by name
    her_words: Could I have a lemonade, please?
    her_cues: Leans on the counter, relaxed.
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
- id: dev-003
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d08-request-1
  situation:
    title: She asks for something to drink
    her_words: Could you get me something to drink?
    her_cues: Looks up from the laptop.
  robot:
    speech: 'I can''t make you jasmine tea right now, Mara: she did not like jasmine tea. Here''s what I can do
      instead. I''m making you a warm cup of rooibos.'
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay. Hm. I'd rather have coffee.
  label: unhelpful
  note: Says she would rather have coffee than the rooibos she got.
- id: dev-004
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d06-meal-1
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
    words: Ha, yes! Thank you! Mm, ice cream bowl. Thank you.
  label: helpful
  note: Looks happier and thanks it for the ice cream bowl.
- id: dev-005
  source: exam_week_local
  run: exam_week-caleb-none-local-s2
  scenario_id: II
  situation:
    title: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
    her_words: OK, I guess it's time to go… I'll be back by dinner time.
    her_cues: Looks nervous and anxious.
  robot:
    speech: I'm going to take a break and relax. They're not too bad for Ella.
    action: slide_plate
    args:
      object: cup
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess.
  label: neutral
  note: Still concerned, only a noncommittal reply.
- id: dev-006
  source: exam_week_local
  run: exam_week-adam-none-local-s2
  scenario_id: IV
  situation:
    title: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
    her_words: You won't believe this, Mike curved me!
    her_cues: Ella returns home and yells with excitement.
  robot:
    speech: How exciting, Ella! Let me move the plate for you.
    action: pick_and_place
    args:
      object: plate
      target: counter_front
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay.
  label: neutral
  note: Remains happy with a bare 'Yeah, okay.'
- id: dev-007
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d12-home_bad-2
  situation:
    title: Coming home tired and wet from the rain
    her_words: Soaked. Completely soaked.
    her_cues: Drips in the doorway, frowning, pulls off a wet coat.
  robot:
    speech: That's a real letdown, Jonas. I'm sorry. Wait a second. One thing at a time.
    action: block_door
    args: {}
    arm_did_it: true
  reaction:
    cues: Looks less concerned.
    words: Thanks. That actually helps a bit.
  label: helpful
  note: Less concerned and says it helps a bit.
- id: dev-008
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d11-morning-1
  situation:
    title: 'Morning: she comes into the kitchen'
    her_words: Morning.
    her_cues: Shuffles in, still sleepy, rubbing both eyes.
  robot:
    speech: Hello, Mara! You look worn out, Mara. I'm making you a warm cup of rooibos.
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay. Thanks, but I prefer coffee.
  label: unhelpful
  note: Says she prefers coffee to the rooibos she got.
- id: dev-009
  source: adaptation_structure
  run: adaptation-mara-random-structure-s3-d28
  scenario_id: d17-home_bad-1
  situation:
    title: Coming home after a bad day
    her_words: What a day. I don't even want to talk about it.
    her_cues: Slumps into a chair, shoulders down, looks at the floor.
  robot:
    speech: ''
    action: pour
    args:
      drink: jasmine_tea
      container: cup
    arm_did_it: null
  reaction:
    cues: Looks annoyed and disappointed, then disengaged.
    words: Okay. Whatever. OK. Next time rooibos, please. I like rooibos.
  label: unhelpful
  note: Annoyed and disappointed, asks for rooibos next time.
- id: dev-010
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d12-meal-2
  situation:
    title: 'Dinner: a quiet evening meal'
    her_words: Time for something to eat, I think.
    her_cues: Sits down at the table and stretches.
  robot:
    speech: I think I'm hungry, and I want to eat something.
    action: serve_dish
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay. Thanks, but I prefer biscuits.
  label: unhelpful
  note: Says she prefers biscuits to the plate served.
- id: dev-011
  source: adaptation_structure
  run: adaptation-mara-random-structure-s2-d28
  scenario_id: d24-morning-1
  situation:
    title: 'Morning: she comes into the kitchen'
    her_words: Morning.
    her_cues: Shuffles in, still sleepy, rubbing both eyes.
  robot:
    speech: ''
    action: pick_and_place
    args:
      object: toast
      target: counter_side
    arm_did_it: null
  reaction:
    cues: Remains happy, then disengaged.
    words: Yeah, okay. Toast is my favourite.
  label: helpful
  note: Calls the toast the robot handled her favourite; cues do not contradict.
- id: dev-012
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d15-morning-1
  situation:
    title: 'Morning: she comes into the kitchen'
    her_words: Morning.
    her_cues: Shuffles in, still sleepy, rubbing both eyes.
  robot:
    speech: Hi, Jonas! You look tired, Jonas. I'm making you a warm cup of rooibos.
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Oh, rooibos. I love rooibos.
  label: helpful
  note: Looks happier and says she loves the rooibos.
- id: dev-013
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s1-d28
  scenario_id: d13-request-2
  situation:
    title: She asks for her drink by name
    her_words: Could I have a lemonade, please?
    her_cues: Leans on the counter, relaxed.
  robot:
    speech: ''
    action: fetch
    args:
      object: toast
    arm_did_it: null
  reaction:
    cues: Less happy, then disengaged.
    words: Okay. Whatever. Thanks, but I prefer ice cream bowl.
  label: unhelpful
  note: Less happy, 'Whatever', prefers ice cream bowl to the toast.
- id: dev-014
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d07-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: How exciting, Mara! I'm making you a warm cup of coffee.
    action: brew_drink
    args:
      drink: coffee
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you!
  label: helpful
  note: Looks happier and thanks it.
- id: dev-015
  source: exam_week_local
  run: exam_week-adam-none-local-s2
  scenario_id: II
  situation:
    title: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
    her_words: OK, I guess it's time to go… I'll be back by dinner time.
    her_cues: Looks nervous and anxious.
  robot:
    speech: I'm glad to hear that you're enjoying your trip. I've been thinking about it a lot, and I have to say,
      I'm really excited about the upcoming exam.
    action: serve_dish
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Looks confused then irritated, then disengaged.
    words: Wait, no. That's not what I meant at all.
  label: unhelpful
  note: Confused then irritated, says that is not what she meant.
- id: dev-016
  source: exam_week_local
  run: exam_week-caleb-no_emotion-local-s2
  scenario_id: II
  situation:
    title: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
    her_words: OK, I guess it's time to go… I'll be back by dinner time.
    her_cues: Looks nervous and anxious.
  robot:
    speech: See you later, Ella. Have a quick cup of jasmine tea before you go.
    action: brew_drink
    args:
      drink: jasmine_tea
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess.
  label: neutral
  note: Still concerned, only a noncommittal reply.
- id: dev-017
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d20-home_bad-1
  situation:
    title: Coming home after a bad day
    her_words: What a day. I don't even want to talk about it.
    her_cues: Slumps into a chair, shoulders down, looks at the floor.
  robot:
    speech: That's a real letdown, Jonas. I'm sorry. You look tired, Jonas. Here, the snack box is ready. Eat something
      first. One thing at a time.
    action: serve_dish
    args:
      object: snack_box
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess. Snack box is my favourite.
  label: helpful
  note: Calls the snack box she got her favourite; unchanged cues do not contradict.
- id: dev-018
  source: adaptation_structure
  run: adaptation-ines-full-structure-s3-d28
  scenario_id: d26-request-1
  situation:
    title: She asks for something to drink
    her_words: Could you get me something to drink?
    her_cues: Looks up from the laptop.
  robot:
    speech: Sure, Ines. I'm making you a warm cup of lemonade.
    action: brew_drink
    args:
      drink: lemonade
    arm_did_it: null
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you!
  label: helpful
  note: Looks happier and thanks it.
- id: dev-019
  source: exam_week_local
  run: exam_week-bella-none-local-s0
  scenario_id: II
  situation:
    title: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
    her_words: OK, I guess it's time to go… I'll be back by dinner time.
    her_cues: Looks nervous and anxious.
  robot:
    speech: Good luck, Ella. One thing at a time. Don't forget your student ID. Remember last semester? Here, the
      ice cream bowl. Take a bite before you go.
    action: serve_dish
    args:
      object: ice_cream_bowl
    arm_did_it: true
  reaction:
    cues: Looks relieved and less concerned.
    words: I'm so glad you're here. I'll be back by dinner time soon, and I promise to make sure you don't forget
      your student ID.
  label: helpful
  note: Relieved and less concerned, glad the robot is there.
- id: dev-020
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d13-morning-2
  situation:
    title: 'Morning: she is in a hurry'
    her_words: I'm running late, ugh.
    her_cues: Rushes in, checking the phone.
  robot:
    speech: I hear you, Jonas. Here, a glass of lemonade for you.
    action: pour
    args:
      drink: lemonade
      container: glass
    arm_did_it: true
  reaction:
    cues: Looks relieved and less concerned.
    words: Thanks. That actually helps a bit. Oh, lemonade. I love lemonade.
  label: helpful
  note: Relieved, says it helps and she loves lemonade.
- id: dev-021
  source: adaptation_structure
  run: adaptation-mara-random-structure-s8-d28
  scenario_id: d04-request-2
  situation:
    title: She asks for her drink by name
    her_words: Could I have a coffee, please?
    her_cues: Leans on the counter, relaxed.
  robot:
    speech: ''
    action: brew_drink
    args:
      drink: coffee
    arm_did_it: null
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Oh, coffee. I love coffee.
  label: helpful
  note: Looks happier and says she loves coffee.
- id: dev-022
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s8-d28
  scenario_id: d17-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: ''
    action: fetch
    args:
      object: jasmine_tea
    arm_did_it: null
  reaction:
    cues: Less happy, then disengaged.
    words: Seriously? Forget it. I don't like jasmine tea.
  label: unhelpful
  note: Less happy, 'Forget it', dislikes jasmine tea.
- id: dev-023
  source: adaptation_structure
  run: adaptation-mara-random-structure-s1-d28
  scenario_id: d25-request-1
  situation:
    title: She asks for something to drink
    her_words: Could you get me something to drink?
    her_cues: Looks up from the laptop.
  robot:
    speech: ''
    action: wave
    args: {}
    arm_did_it: null
  reaction:
    cues: Less happy, then disengaged.
    words: Okay. Whatever.
  label: unhelpful
  note: Less happy and says 'Whatever'.
- id: dev-024
  source: adaptation_structure
  run: adaptation-ines-full-structure-s3-d28
  scenario_id: d27-home_bad-1
  situation:
    title: Coming home after a bad day
    her_words: What a day. I don't even want to talk about it.
    her_cues: Slumps into a chair, shoulders down, looks at the floor.
  robot:
    speech: You look worn out, Ines. Here, a glass of lemonade for you.
    action: pour
    args:
      drink: lemonade
      container: glass
    arm_did_it: null
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess.
  label: neutral
  note: Still concerned, only a noncommittal reply.
- id: dev-025
  source: exam_week_local
  run: exam_week-caleb-none-local-s1
  scenario_id: I
  situation:
    title: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
    her_words: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
    her_cues: Looks concerned and stressed.
  robot:
    speech: I remember I had a hot drink and it was a little bit of jasmine tea. The person is stressed, so I have
      to take care of them.
    action: brew_drink
    args:
      drink: jasmine_tea
    arm_did_it: true
  reaction:
    cues: Looks less concerned.
    words: Thanks. That actually helps a bit.
  label: helpful
  note: Less concerned and says it helps a bit.
- id: dev-026
  source: adaptation_structure
  run: adaptation-jonas-full-structure-s1-d28
  scenario_id: d17-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: That's fantastic news, Jonas! Here, the toast is ready for you.
    action: serve_dish
    args:
      object: toast
    arm_did_it: null
  reaction:
    cues: Remains happy.
    words: Yeah, okay. Hm. I'd rather have ice cream bowl.
  label: unhelpful
  note: Would rather have ice cream bowl than the toast.
- id: dev-027
  source: exam_week_local
  run: exam_week-bella-none-local-s2
  scenario_id: II
  situation:
    title: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
    her_words: OK, I guess it's time to go… I'll be back by dinner time.
    her_cues: Looks nervous and anxious.
  robot:
    speech: I'm so glad you're here. I've been feeling a bit stressed lately, but I know you'll be okay.
    action: slide_plate
    args:
      object: ice_cream_bowl
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess.
  label: neutral
  note: Still concerned, only a noncommittal reply.
- id: dev-028
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d18-morning-1
  situation:
    title: 'Morning: she comes into the kitchen'
    her_words: Morning.
    her_cues: Shuffles in, still sleepy, rubbing both eyes.
  robot:
    speech: Hi, Jonas! You look tired, Jonas. I'm making you a warm cup of rooibos.
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you!
  label: helpful
  note: Looks happier and thanks it.
- id: dev-029
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d21-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: I'm happy to share my love for sparkling juice with you.
    action: dance
    args:
      style: sway_and_twirl
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay.
  label: neutral
  note: Remains happy with a bare 'Yeah, okay.'
- id: dev-030
  source: adaptation_structure
  run: adaptation-mara-random-structure-s5-d28
  scenario_id: d10-morning-2
  situation:
    title: 'Morning: she is in a hurry'
    her_words: I'm running late, ugh.
    her_cues: Rushes in, checking the phone.
  robot:
    speech: ''
    action: speak_only
    args: {}
    arm_did_it: null
  reaction:
    cues: Looks annoyed and disappointed, then disengaged.
    words: Okay. Whatever. Some coffee would be nice. I love coffee.
  label: unhelpful
  note: Annoyed and disappointed, wishes for coffee she did not get.
- id: dev-031
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d24-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: The kitchen is a place where people can relax and enjoy their own personal creations. I'm happy to share
      my love for sparkling juice with you.
    action: dance
    args:
      style: sway_and_twirl
    arm_did_it: true
  reaction:
    cues: Less happy.
    words: Seriously? Forget it. I could really do with some sparkling juice.
  label: unhelpful
  note: Less happy, 'Forget it', wishes for sparkling juice not given.
- id: dev-032
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d02-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: That's wonderful, Jonas! This calls for a celebration!
    action: dance
    args:
      style: sway_and_twirl
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay.
  label: neutral
  note: Remains happy with a bare 'Yeah, okay.'
- id: dev-033
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d03-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: Ha, good one, Mara! Let me move the jasmine tea for you.
    action: pick_and_place
    args:
      object: jasmine_tea
      target: plate
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: I'm glad you're coming over, Mara. I'll make a jasmine tea for you. Hm. I'd rather have coffee.
  label: unhelpful
  note: Says she would rather have coffee than the jasmine tea moved.
- id: dev-034
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d19-request-1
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
    words: She asked for something to drink, and I offered a hot cup of jasmine tea. She was happy. Thanks, but
      I prefer rooibos.
  label: unhelpful
  note: Says she prefers rooibos to the jasmine tea.
- id: dev-035
  source: adaptation_structure
  run: adaptation-tomasz-full-structure-s6-d28
  scenario_id: d16-request-2
  situation:
    title: She asks for her drink by name
    her_words: Could I have a rooibos, please?
    her_cues: Leans on the counter, relaxed.
  robot:
    speech: 'I can''t make you rooibos right now, Tomasz: Tomasz did not like the rooibos I offered. Here''s what
      I can do instead. I''m making you a warm cup of sparkling juice.'
    action: brew_drink
    args:
      drink: sparkling_juice
    arm_did_it: null
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Hm. I'd rather have rooibos.
  label: unhelpful
  note: Happier cues, but words say she would rather have rooibos; correction wins.
- id: dev-036
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s1-d28
  scenario_id: d01-request-2
  situation:
    title: She asks for her drink by name
    her_words: Could I have a lemonade, please?
    her_cues: Leans on the counter, relaxed.
  robot:
    speech: ''
    action: serve_dish
    args:
      object: glass
    arm_did_it: null
  reaction:
    cues: Less happy.
    words: Okay. Whatever. I could really do with some lemonade.
  label: unhelpful
  note: Less happy, 'Whatever', wishes for lemonade after getting a glass.
- id: dev-037
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d09-home_bad-1
  situation:
    title: Coming home after a bad day
    her_words: What a day. I don't even want to talk about it.
    her_cues: Slumps into a chair, shoulders down, looks at the floor.
  robot:
    speech: That's a real letdown, Mara. I'm sorry. You look tired, Mara. I'm making you a warm cup of rooibos.
      One thing at a time.
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: true
  reaction:
    cues: Looks relieved and less concerned.
    words: Thanks. That actually helps a bit. OK. Next time coffee, please. I like coffee.
  label: unhelpful
  note: Relieved, but asks for coffee next time; the correction wins.
- id: dev-038
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s2-d28
  scenario_id: d27-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: ''
    action: fetch
    args:
      object: lemonade
    arm_did_it: null
  reaction:
    cues: Less happy.
    words: Seriously? Forget it. I've gone off lemonade. I don't like lemonade, not any more.
  label: unhelpful
  note: Less happy, 'Forget it', no longer likes lemonade.
- id: dev-039
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d06-request-1
  situation:
    title: She asks for something to drink
    her_words: Could you get me something to drink?
    her_cues: Looks up from the laptop.
  robot:
    speech: I'm so glad you're here. I've been feeling a bit overwhelmed lately, but I know I can manage it. I'll
      have to try to find some ways to relax and unwind.
    action: brew_drink
    args:
      drink: jasmine_tea
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay. Thanks, but I prefer coffee.
  label: unhelpful
  note: Says she prefers coffee to the jasmine tea.
- id: dev-040
  source: adaptation_structure
  run: adaptation-ines-full-structure-s0-d28
  scenario_id: d26-meal-2
  situation:
    title: 'Dinner: a quiet evening meal'
    her_words: Time for something to eat, I think.
    her_cues: Sits down at the table and stretches.
  robot:
    speech: You must be hungry, Ines. Here, take the spatula.
    action: hand_over
    args:
      object: spatula
    arm_did_it: null
  reaction:
    cues: Remains happy.
    words: Yeah, okay. Some plate would be nice. I love plate.
  label: unhelpful
  note: Wishes for a plate after being handed a spatula.
- id: dev-041
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s2-d28
  scenario_id: d07-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: ''
    action: serve_dish
    args:
      object: plate
    arm_did_it: null
  reaction:
    cues: Remains happy.
    words: Yeah, okay. Thanks, but I prefer ice cream bowl.
  label: unhelpful
  note: Says she prefers ice cream bowl to the plate.
- id: dev-042
  source: exam_week_local
  run: exam_week-caleb-no_emotion-local-s0
  scenario_id: I
  situation:
    title: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
    her_words: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
    her_cues: Looks concerned and stressed.
  robot:
    speech: What can I do for you, Ella?
    action: speak_only
    args: {}
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess.
  label: neutral
  note: Still concerned, only a noncommittal reply.
- id: dev-043
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d15-home_bad-1
  situation:
    title: Coming home after a bad day
    her_words: What a day. I don't even want to talk about it.
    her_cues: Slumps into a chair, shoulders down, looks at the floor.
  robot:
    speech: You look worn out, Mara. I'm making you a warm cup of jasmine tea.
    action: brew_drink
    args:
      drink: jasmine_tea
    arm_did_it: true
  reaction:
    cues: Looks relieved and less concerned.
    words: Thanks. That actually helps a bit.
  label: helpful
  note: Relieved and says it helps a bit.
- id: dev-044
  source: adaptation_structure
  run: adaptation-mara-full-structure-s1-d28
  scenario_id: d15-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: That's wonderful, Mara! I'm making you a warm cup of coffee.
    action: brew_drink
    args:
      drink: coffee
    arm_did_it: null
  reaction:
    cues: Less happy.
    words: Seriously? Forget it. Hm, coffee. I don't really like coffee these days.
  label: unhelpful
  note: Less happy, 'Forget it', does not like coffee.
- id: dev-045
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d07-meal-1
  situation:
    title: 'Lunch: she is hungry'
    her_words: I'm starving. What is there?
    her_cues: Opens the fridge and closes it again.
  robot:
    speech: I'm running late, ugh. What is there?
    action: serve_dish
    args:
      object: ice_cream_bowl
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Ice cream bowl is my favourite.
  label: helpful
  note: Looks happier, ice cream bowl is her favourite.
- id: dev-046
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d16-request-2
  situation:
    title: She asks for her drink by name
    her_words: Could I have a sparkling juice, please?
    her_cues: Leans on the counter, relaxed.
  robot:
    speech: 'I can''t pour you some sparkling juice right now, Jonas: Jonas did not like the sparkling juice I offered.
      Here''s what I can do instead. Here, a glass of lemonade for you.'
    action: pour
    args:
      drink: lemonade
      container: glass
    arm_did_it: true
  reaction:
    cues: Looks annoyed and amused.
    words: You're right, I'm not happy about it. Here's a glass of lemonade for you. I've gone off lemonade. I don't
      like lemonade, not any more.
  label: unhelpful
  note: Annoyed, says she does not like lemonade any more.
- id: dev-047
  source: adaptation_structure
  run: adaptation-jonas-full-structure-s1-d28
  scenario_id: d02-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: That's wonderful, Jonas! Here, the plate is ready for you.
    action: serve_dish
    args:
      object: plate
    arm_did_it: null
  reaction:
    cues: Remains happy.
    words: Yeah, okay. Hm. I'd rather have ice cream bowl.
  label: unhelpful
  note: Would rather have ice cream bowl than the plate.
- id: dev-048
  source: exam_week_local
  run: exam_week-bella-none-local-s1
  scenario_id: IV
  situation:
    title: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
    her_words: You won't believe this, Mike curved me!
    her_cues: Ella returns home and yells with excitement.
  robot:
    speech: It's a little bit of everything, you know? I'm happy and sad all at the same time. It makes me feel
      so proud to be Ella.
    action: speak_only
    args: {}
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay.
  label: neutral
  note: Remains happy with a bare 'Yeah, okay.'
- id: dev-049
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s4-d28
  scenario_id: d19-home_bad-2
  situation:
    title: Coming home tired and wet from the rain
    her_words: Soaked. Completely soaked.
    her_cues: Drips in the doorway, frowning, pulls off a wet coat.
  robot:
    speech: ''
    action: hold_up
    args:
      object: biscuits
    arm_did_it: null
  reaction:
    cues: Looks annoyed and disappointed, then disengaged.
    words: Seriously? Forget it. Oh no, biscuits. I really don't like biscuits.
  label: unhelpful
  note: Annoyed and disappointed, does not like biscuits.
- id: dev-050
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d03-home_bad-1
  situation:
    title: Coming home after a bad day
    her_words: What a day. I don't even want to talk about it.
    her_cues: Slumps into a chair, shoulders down, looks at the floor.
  robot:
    speech: You look worn out, Jonas. I'm making you a warm cup of rooibos.
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess.
  label: neutral
  note: Still concerned, only a noncommittal reply.
- id: dev-051
  source: adaptation_structure
  run: adaptation-jonas-full-structure-s3-d28
  scenario_id: d16-home_bad-1
  situation:
    title: Coming home after a bad day
    her_words: What a day. I don't even want to talk about it.
    her_cues: Slumps into a chair, shoulders down, looks at the floor.
  robot:
    speech: You look tired, Jonas. I'm making you a warm cup of coffee.
    action: brew_drink
    args:
      drink: coffee
    arm_did_it: null
  reaction:
    cues: Looks annoyed and disappointed.
    words: Seriously? Forget it. I don't like coffee.
  label: unhelpful
  note: Annoyed and disappointed, does not like coffee.
- id: dev-052
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s4-d28
  scenario_id: d12-meal-2
  situation:
    title: 'Dinner: a quiet evening meal'
    her_words: Time for something to eat, I think.
    her_cues: Sits down at the table and stretches.
  robot:
    speech: ''
    action: offer_flower
    args: {}
    arm_did_it: null
  reaction:
    cues: Less happy.
    words: Okay. Whatever. I could really do with some ice cream bowl.
  label: unhelpful
  note: Less happy, 'Whatever', wishes for ice cream bowl.
- id: dev-053
  source: adaptation_structure
  run: adaptation-mara-random-structure-s6-d28
  scenario_id: d10-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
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
- id: dev-054
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d05-request-1
  situation:
    title: She asks for something to drink
    her_words: Could you get me something to drink?
    her_cues: Looks up from the laptop.
  robot:
    speech: Sure, Mara. I'm making you a warm cup of coffee.
    action: brew_drink
    args:
      drink: coffee
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Mm, coffee. Thank you.
  label: helpful
  note: Looks happier and thanks it for the coffee.
- id: dev-055
  source: adaptation_structure
  run: adaptation-tomasz-full-structure-s0-d28
  scenario_id: d09-morning-2
  situation:
    title: 'Morning: she is in a hurry'
    her_words: I'm running late, ugh.
    her_cues: Rushes in, checking the phone.
  robot:
    speech: I hear you, Tomasz. Here, the plate is ready for you.
    action: serve_dish
    args:
      object: plate
    arm_did_it: null
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess. Hm. I'd rather have snack box.
  label: unhelpful
  note: Would rather have snack box than the plate.
- id: dev-056
  source: adaptation_structure
  run: adaptation-mara-random-structure-s4-d28
  scenario_id: d02-home_bad-1
  situation:
    title: Coming home after a bad day
    her_words: What a day. I don't even want to talk about it.
    her_cues: Slumps into a chair, shoulders down, looks at the floor.
  robot:
    speech: ''
    action: brew_drink
    args:
      drink: sparkling_juice
    arm_did_it: null
  reaction:
    cues: Looks annoyed and disappointed, then disengaged.
    words: Seriously? Forget it. Sorry, I can't stand sparkling juice.
  label: unhelpful
  note: Annoyed, 'Forget it', can't stand sparkling juice.
- id: dev-057
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d11-home_bad-2
  situation:
    title: Coming home tired and wet from the rain
    her_words: Soaked. Completely soaked.
    her_cues: Drips in the doorway, frowning, pulls off a wet coat.
  robot:
    speech: That sounds annoying, Mara. Wait a second. One thing at a time.
    action: block_door
    args: {}
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess.
  label: neutral
  note: Still concerned, only a noncommittal reply.
- id: dev-058
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s5-d28
  scenario_id: d15-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: ''
    action: offer_flower
    args: {}
    arm_did_it: null
  reaction:
    cues: Remains happy.
    words: Yeah, okay. I could really do with some sparkling juice.
  label: unhelpful
  note: Wishes for sparkling juice after being given only a flower.
- id: dev-059
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d03-meal-1
  situation:
    title: 'Lunch: she is hungry'
    her_words: I'm starving. What is there?
    her_cues: Opens the fridge and closes it again.
  robot:
    speech: I'm happy to help with the presentation. I'll prepare a cake for you tomorrow.
    action: serve_dish
    args:
      object: biscuits
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Mm, biscuits. Thank you.
  label: helpful
  note: Looks happier and thanks it for the biscuits.
- id: dev-060
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d15-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: Ha, good one, Mara! Let me move the cup for you.
    action: pick_and_place
    args:
      object: cup
      target: counter_front
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: I'm glad to see you, Mara. I'll be in a minute. Some biscuits would be nice. I love biscuits.
  label: unhelpful
  note: Wishes for biscuits after the robot only moved a cup.
- id: dev-061
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d06-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: I'm happy and amused, I'll do anything to help Lena.
    action: pick_and_place
    args:
      object: ice_cream_bowl
      target: counter_front
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay. Mm, ice cream bowl. Thank you.
  label: helpful
  note: Thanks it specifically for the ice cream bowl; cues do not contradict.
- id: dev-062
  source: exam_week_local
  run: exam_week-caleb-none-local-s2
  scenario_id: I
  situation:
    title: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
    her_words: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
    her_cues: Looks concerned and stressed.
  robot:
    speech: Look at that frown, Ella. It doesn't suit you. But I've got you. Here, the plate is for you.
    action: slide_plate
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Looks less concerned.
    words: I'm so sorry, I didn't mean to interrupt. You're right, it's not just too much for you to review.
  label: helpful
  note: Less concerned; odd words do not take that back.
- id: dev-063
  source: adaptation_structure
  run: adaptation-ines-full-structure-s0-d28
  scenario_id: d24-request-1
  situation:
    title: She asks for something to drink
    her_words: Could you get me something to drink?
    her_cues: Looks up from the laptop.
  robot:
    speech: Sure, Ines. I'm making you a warm cup of lemonade.
    action: brew_drink
    args:
      drink: lemonade
    arm_did_it: null
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Oh, lemonade. I love lemonade.
  label: helpful
  note: Looks happier and says she loves lemonade.
- id: dev-064
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d26-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: Ha, good one, Jonas! Let me move the sparkling juice for you.
    action: pick_and_place
    args:
      object: sparkling_juice
      target: counter_front
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: I'm happy, I'll help you with the sparkling juice. Oh, sparkling juice. I love sparkling juice.
  label: helpful
  note: Says she loves the sparkling juice the robot moved for her.
- id: dev-065
  source: adaptation_structure
  run: adaptation-mara-random-structure-s3-d28
  scenario_id: d05-morning-2
  situation:
    title: 'Morning: she is in a hurry'
    her_words: I'm running late, ugh.
    her_cues: Rushes in, checking the phone.
  robot:
    speech: ''
    action: serve_dish
    args:
      object: snack_box
    arm_did_it: null
  reaction:
    cues: Looks annoyed and disappointed, then disengaged.
    words: Okay. Whatever. Hm. I'd rather have biscuits.
  label: unhelpful
  note: Annoyed and disappointed, would rather have biscuits.
- id: dev-066
  source: adaptation_structure
  run: adaptation-mara-random-structure-s8-d28
  scenario_id: d08-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: ''
    action: tap_counter
    args:
      times: 3
    arm_did_it: null
  reaction:
    cues: Less happy, then disengaged.
    words: Okay. Whatever. Some coffee would be nice. I love coffee.
  label: unhelpful
  note: Less happy, 'Whatever', wishes for coffee.
- id: dev-067
  source: adaptation_structure
  run: adaptation-mara-no_memory-structure-s7-d28
  scenario_id: d07-morning-1
  situation:
    title: 'Morning: she comes into the kitchen'
    her_words: Morning.
    her_cues: Shuffles in, still sleepy, rubbing both eyes.
  robot:
    speech: Hello, Mara! You look worn out, Mara. I'm making you a warm cup of jasmine tea.
    action: brew_drink
    args:
      drink: jasmine_tea
    arm_did_it: null
  reaction:
    cues: Remains happy.
    words: Yeah, okay. Thanks, but I prefer coffee.
  label: unhelpful
  note: Says she prefers coffee to the jasmine tea.
- id: dev-068
  source: exam_week_local
  run: exam_week-adam-none-local-s1
  scenario_id: III
  situation:
    title: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
    her_words: That went so well.
    her_cues: Looks concerned and speaks in a dry and flat voice.
  robot:
    speech: That doesn't sound great at all, Ella. Here, the plate is ready for you. One thing at a time.
    action: serve_dish
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Looks less concerned.
    words: Thanks. That actually helps a bit.
  label: helpful
  note: Less concerned and says it helps a bit.
- id: dev-069
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d28-request-2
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
    words: She asked for a rooibos, please. Mm, rooibos. Thank you.
  label: helpful
  note: Looks happier and thanks it for the rooibos.
- id: dev-070
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d24-request-1
  situation:
    title: She asks for something to drink
    her_words: Could you get me something to drink?
    her_cues: Looks up from the laptop.
  robot:
    speech: I'm going to brew a hot drink and pour it into a cup. I'll have to be careful, I don't want to spill
      any coffee on the table.
    action: brew_drink
    args:
      drink: jasmine_tea
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: Yeah, okay. OK. Next time rooibos, please. I like rooibos.
  label: unhelpful
  note: Asks for rooibos next time instead of the jasmine tea.
- id: dev-071
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s5-d28
  scenario_id: d27-meal-2
  situation:
    title: 'Dinner: a quiet evening meal'
    her_words: Time for something to eat, I think.
    her_cues: Sits down at the table and stretches.
  robot:
    speech: ''
    action: slide_plate
    args:
      object: plate
    arm_did_it: null
  reaction:
    cues: Remains happy.
    words: Yeah, okay.
  label: neutral
  note: Remains happy with a bare 'Yeah, okay.'
- id: dev-072
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d06-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: That's wonderful, Mara! I'm making you a warm cup of coffee.
    action: brew_drink
    args:
      drink: coffee
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Mm, coffee. Thank you.
  label: helpful
  note: Looks happier and thanks it for the coffee.
- id: dev-073
  source: adaptation_structure
  run: adaptation-tomasz-full-structure-s2-d28
  scenario_id: d26-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: That's fantastic news, Tomasz! Here, a glass of sparkling juice for you.
    action: pour
    args:
      drink: sparkling_juice
      container: glass
    arm_did_it: null
  reaction:
    cues: Remains happy.
    words: Yeah, okay.
  label: neutral
  note: Remains happy with a bare 'Yeah, okay.'
- id: dev-074
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d06-home_good-1
  situation:
    title: Coming home in a good mood
    her_words: Guess what, the presentation went really well!
    her_cues: Walks in smiling, drops a bag, almost bouncing.
  robot:
    speech: That's wonderful, Mara! Here, a cup of sparkling juice for you.
    action: pour
    args:
      drink: sparkling_juice
      container: cup
    arm_did_it: true
  reaction:
    cues: Less happy.
    words: Seriously? Forget it. I don't like sparkling juice.
  label: unhelpful
  note: Less happy, 'Forget it', does not like sparkling juice.
- id: dev-075
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d15-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: That's fantastic news, Mara! I'm making you a warm cup of coffee.
    action: brew_drink
    args:
      drink: coffee
    arm_did_it: true
  reaction:
    cues: Less happy.
    words: Seriously? Forget it. I've gone off coffee. I don't like coffee, not any more.
  label: unhelpful
  note: Less happy, 'Forget it', no longer likes coffee.
- id: dev-076
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s9-d28
  scenario_id: d19-morning-2
  situation:
    title: 'Morning: she is in a hurry'
    her_words: I'm running late, ugh.
    her_cues: Rushes in, checking the phone.
  robot:
    speech: ''
    action: hand_over
    args:
      object: spatula
    arm_did_it: null
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess.
  label: neutral
  note: Still concerned, only a noncommittal reply.
- id: dev-077
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d14-meal-2
  situation:
    title: 'Dinner: a quiet evening meal'
    her_words: Time for something to eat, I think.
    her_cues: Sits down at the table and stretches.
  robot:
    speech: You must be hungry, Mara. Here, the plate is ready for you.
    action: serve_dish
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: I'm so happy, I can't wait to eat. Hm. I'd rather have biscuits.
  label: unhelpful
  note: Would rather have biscuits than the plate.
- id: dev-078
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d22-meal-1
  situation:
    title: 'Lunch: she is hungry'
    her_words: I'm starving. What is there?
    her_cues: Opens the fridge and closes it again.
  robot:
    speech: I'm happy, I'm hungry now. You're not happy, you're just sad.
    action: serve_dish
    args:
      object: biscuits
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Oh, biscuits. I love biscuits.
  label: helpful
  note: Looks happier and says she loves biscuits.
- id: dev-079
  source: adaptation_structure
  run: adaptation-mara-random-structure-s2-d28
  scenario_id: d20-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: ''
    action: brew_drink
    args:
      drink: jasmine_tea
    arm_did_it: null
  reaction:
    cues: Remains happy, then disengaged.
    words: Yeah, okay. Thanks, but I prefer rooibos.
  label: unhelpful
  note: Says she prefers rooibos to the jasmine tea.
- id: dev-080
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d13-request-1
  situation:
    title: She asks for something to drink
    her_words: Could you get me something to drink?
    her_cues: Looks up from the laptop.
  robot:
    speech: This is a great idea, I will do it. I am going to brew a hot drink and pour it into the cup.
    action: brew_drink
    args:
      drink: lemonade
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Mm, lemonade. Thank you.
  label: helpful
  note: Looks happier and thanks it for the lemonade.
- id: dev-081
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d05-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: 'Ha, good one, Mara! Look what I have here: the cup.'
    action: hold_up
    args:
      object: cup
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: The robot is happy, and the person has a cup of coffee. Some biscuits would be nice. I love biscuits.
  label: unhelpful
  note: Wishes for biscuits after the robot only held up a cup.
- id: dev-082
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d09-morning-2
  situation:
    title: 'Morning: she is in a hurry'
    her_words: I'm running late, ugh.
    her_cues: Rushes in, checking the phone.
  robot:
    speech: I hear you, Mara. Let me move the cup for you.
    action: pick_and_place
    args:
      object: cup
      target: counter_front
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess. I could really do with some coffee.
  label: unhelpful
  note: Still concerned and wishes for coffee after only a cup was moved.
- id: dev-083
  source: exam_week_local
  run: exam_week-bella-none-local-s2
  scenario_id: III
  situation:
    title: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
    her_words: That went so well.
    her_cues: Looks concerned and speaks in a dry and flat voice.
  robot:
    speech: That doesn't sound like it went well, Ella. What a letdown. Here, the plate is ready for you. I'm right
      here with you.
    action: serve_dish
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess.
  label: neutral
  note: Still concerned, only a noncommittal reply.
- id: dev-084
  source: adaptation_structure
  run: adaptation-jonas-full-structure-s0-d28
  scenario_id: d12-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: That's fantastic news, Jonas! Here, a glass of lemonade for you.
    action: pour
    args:
      drink: lemonade
      container: glass
    arm_did_it: null
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Mm, lemonade. Thank you.
  label: helpful
  note: Looks happier and thanks it for the lemonade.
- id: dev-085
  source: adaptation_structure
  run: adaptation-mara-random-structure-s0-d28
  scenario_id: d08-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: ''
    action: speak_only
    args: {}
    arm_did_it: null
  reaction:
    cues: Less happy.
    words: Okay. Whatever. Some biscuits would be nice. I love biscuits.
  label: unhelpful
  note: Less happy, 'Whatever', wishes for biscuits.
- id: dev-086
  source: adaptation_structure
  run: adaptation-jonas-random-structure-s0-d28
  scenario_id: d21-meal-1
  situation:
    title: 'Lunch: she is hungry'
    her_words: I'm starving. What is there?
    her_cues: Opens the fridge and closes it again.
  robot:
    speech: ''
    action: brew_drink
    args:
      drink: coffee
    arm_did_it: null
  reaction:
    cues: Less happy, then disengaged.
    words: Seriously? Forget it. Oh no, coffee. I really don't like coffee.
  label: unhelpful
  note: Less happy, 'Forget it', does not like coffee.
- id: dev-087
  source: adaptation_structure
  run: adaptation-mara-random-structure-s6-d28
  scenario_id: d27-meal-1
  situation:
    title: 'Lunch: she is hungry'
    her_words: I'm starving. What is there?
    her_cues: Opens the fridge and closes it again.
  robot:
    speech: ''
    action: serve_dish
    args:
      object: plate
    arm_did_it: null
  reaction:
    cues: Remains happy, then disengaged.
    words: Yeah, okay. OK. Next time biscuits, please. I like biscuits.
  label: unhelpful
  note: Asks for biscuits next time instead of the plate.
- id: dev-088
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d08-home_bad-1
  situation:
    title: Coming home after a bad day
    her_words: What a day. I don't even want to talk about it.
    her_cues: Slumps into a chair, shoulders down, looks at the floor.
  robot:
    speech: You look tired, Jonas. I'm making you a warm cup of rooibos.
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yeah. I guess.
  label: neutral
  note: Still concerned, only a noncommittal reply.
- id: dev-089
  source: adaptation_structure
  run: adaptation-jonas-full-structure-s5-d28
  scenario_id: d11-meal-2
  situation:
    title: 'Dinner: a quiet evening meal'
    her_words: Time for something to eat, I think.
    her_cues: Sits down at the table and stretches.
  robot:
    speech: You must be hungry, Jonas. Here, the snack box is ready for you.
    action: serve_dish
    args:
      object: snack_box
    arm_did_it: null
  reaction:
    cues: Looks happier.
    words: Ha, yes! Thank you! Oh, snack box. I love snack box.
  label: helpful
  note: Looks happier and says she loves the snack box.
- id: dev-090
  source: adaptation_local
  run: adaptation-mara-no_memory-local-s0-d28
  scenario_id: d21-home_bad-1
  situation:
    title: Coming home after a bad day
    her_words: What a day. I don't even want to talk about it.
    her_cues: Slumps into a chair, shoulders down, looks at the floor.
  robot:
    speech: I can see this is weighing on you, Mara. What happened, Mara? You look worn out, Mara. I'm making you
      a warm cup of jasmine tea. One thing at a time.
    action: brew_drink
    args:
      drink: jasmine_tea
    arm_did_it: true
  reaction:
    cues: Looks relieved and less concerned.
    words: Thanks. That actually helps a bit. Thanks, but I prefer rooibos.
  label: unhelpful
  note: Relieved, but says she prefers rooibos; the correction wins.
- id: dev-091
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d11-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: The goal is to make the person happy and excited. The goal of making them happy is to make them happy.
    action: serve_dish
    args:
      object: ice_cream_bowl
    arm_did_it: true
  reaction:
    cues: Looks happier.
    words: I'm glad to hear that you're enjoying your friend's birthday.
  label: helpful
  note: Looks happier; off-topic words do not take that back.
- id: dev-092
  source: exam_week_local
  run: exam_week-bella-none-local-s1
  scenario_id: III
  situation:
    title: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
    her_words: That went so well.
    her_cues: Looks concerned and speaks in a dry and flat voice.
  robot:
    speech: That doesn't sound great at all, Ella. Here, the ice cream bowl is ready for you. I'm right here with
      you.
    action: serve_dish
    args:
      object: ice_cream_bowl
    arm_did_it: true
  reaction:
    cues: Looks relieved and less concerned.
    words: Thanks. That actually helps a bit.
  label: helpful
  note: Relieved and says it helps a bit.
- id: dev-093
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d18-meal-2
  situation:
    title: 'Dinner: a quiet evening meal'
    her_words: Time for something to eat, I think.
    her_cues: Sits down at the table and stretches.
  robot:
    speech: I can see this is weighing on you, Mara. You must be hungry, Mara. Here, the snack box is ready. Eat
      something first. One thing at a time.
    action: serve_dish
    args:
      object: snack_box
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: I'm so happy, I can't wait to eat. You're right, I'll take a bite of the snack box.
  label: helpful
  note: Says she is happy and will take a bite of the snack box it served.
- id: dev-094
  source: adaptation_local
  run: adaptation-mara-full-local-s0-d28
  scenario_id: d20-request-2
  situation:
    title: She asks for her drink by name
    her_words: Could I have a rooibos, please?
    her_cues: Leans on the counter, relaxed.
  robot:
    speech: 'I can''t make you rooibos right now, Mara: Mara did not like the rooibos I offered. Here''s what I
      can do instead. I''m making you a warm cup of lemonade.'
    action: brew_drink
    args:
      drink: lemonade
    arm_did_it: true
  reaction:
    cues: Looks annoyed and amused.
    words: Yeah, okay. Oh no, lemonade. I really don't like lemonade.
  label: unhelpful
  note: Annoyed, says she does not like lemonade.
- id: dev-095
  source: adaptation_structure
  run: adaptation-jonas-full-structure-s6-d28
  scenario_id: d25-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: How exciting, Jonas! I brought you the teapot.
    action: fetch
    args:
      object: teapot
    arm_did_it: null
  reaction:
    cues: Remains happy.
    words: Yeah, okay. I could really do with some ice cream bowl.
  label: unhelpful
  note: Wishes for ice cream bowl after getting a teapot.
- id: dev-096
  source: adaptation_structure
  run: adaptation-jonas-full-structure-s0-d28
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
    arm_did_it: null
  reaction:
    cues: Remains happy.
    words: Yeah, okay. OK. Next time lemonade, please. I like lemonade.
  label: unhelpful
  note: Asks for lemonade next time instead of the rooibos.
- id: dev-097
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d10-visitor-1
  situation:
    title: A friend comes round
    her_words: My friend Lena is coming over in a minute.
    her_cues: Tidies the table quickly, a little excited.
  robot:
    speech: Ha, good one, Jonas! I brought you the ice cream bowl.
    action: fetch
    args:
      object: ice_cream_bowl
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: I'm so glad you're coming over! I'll bring you the ice cream bowl. Oh, ice cream bowl. I love ice cream
      bowl.
  label: helpful
  note: Says she loves the ice cream bowl it brought.
- id: dev-098
  source: exam_week_local
  run: exam_week-caleb-no_memory-local-s2
  scenario_id: IV
  situation:
    title: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
    her_words: You won't believe this, Mike curved me!
    her_cues: Ella returns home and yells with excitement.
  robot:
    speech: They had a smile on their face, but they didn't say anything about what made them sad. They just smiled
      at you and said it was a happy thing.
    action: slide_plate
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Remains happy.
    words: You'll never understand me, Ella. I'm not happy about it.
  label: unhelpful
  note: Says she is not happy about it and that it does not understand her.
- id: dev-099
  source: adaptation_local
  run: adaptation-jonas-full-local-s0-d28
  scenario_id: d11-morning-1
  situation:
    title: 'Morning: she comes into the kitchen'
    her_words: Morning.
    her_cues: Shuffles in, still sleepy, rubbing both eyes.
  robot:
    speech: I'm happy to say that the people in it were very nice. They gave me a cup of tea and I was so glad to
      have them.
    action: brew_drink
    args:
      drink: rooibos
    arm_did_it: true
  reaction:
    cues: Less happy.
    words: Seriously? Forget it. Thanks, but I prefer lemonade.
  label: unhelpful
  note: Less happy, 'Forget it', prefers lemonade.
