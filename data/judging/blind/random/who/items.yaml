items:
- id: w001
  story: night_shift
  scenario: Day 1, 07:45 - Priya is hungry
  time: Day 1 (morning)
  person: Priya
  says: Could you get me something to eat?
  shows: Her stomach growls; she sits down heavily at the table.
  robot_says: Right away. Here's the plate.
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w002
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: Good for you, Ella. Oh, you look so excited! So Mike was kind to you on the fluids final! I'm so relieved
    the fluids final went well. I poured you some sparkling juice!
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: sparkling juice (bottle of
    sparkling juice, Ella''s favourite); container: glass (drinking glass))'
- id: w003
  story: night_shift
  scenario: Day 2, 08:00 - Priya after a hard night
  time: Day 2 (morning)
  person: Priya
  says: Phew. What a night - but the patient in bed four pulled through.
  shows: Exhales deeply, her shoulders drop, a tired smile.
  robot_says: 'That deserves a proper celebration, Priya! You seem happy! Your shift, sorted, and you were so worried!
    Kettle''s on: chamomile for you.'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
- id: w004
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: Hm, you look stressed. Right, that tone tells me the fluids final went badly. One plate, sliding your
    way.
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w005
  story: night_shift
  scenario: Day 1, 19:30 - Priya asks for milk
  time: Day 1 (evening)
  person: Priya
  says: Can you pour me a glass of milk?
  shows: Stands by the fridge in her scrubs, calm.
  robot_says: 'Well, I''d better not pour you milk: you are lactose intolerant. One oat milk, poured.'
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: oat milk (carton of oat milk);
    container: glass (drinking glass))'
- id: w006
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: Go show the world what you've got! Your student ID! You forgot it last semester, remember? I really
    hope the fluids final goes well for you.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
- id: w007
  story: night_shift
  scenario: Day 1, 07:30 - Priya home after a night shift
  time: Day 1 (morning)
  person: Priya
  says: Morning.
  shows: Drops her bag by the door, yawns and rubs her eyes; moves slowly.
  robot_says: Morning. The kitchen's ready when you are, Priya. Oh, you look so tired. Your favourite chamomile
    coming up! Put your feet up, the rest can wait!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
- id: w008
  story: night_shift
  scenario: Day 1, 20:30 - Priya leaves for her shift
  time: Day 1 (evening)
  person: Priya
  says: Right, off to work.
  shows: Grabs her coat and heads for the door in a hurry.
  robot_says: 'Oh, already? Okay, take care of yourself! One thing before you go: your badge. Go make your shift
    a good one!'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: badge (hospital ID badge on a lanyard))'
- id: w009
  story: night_shift
  scenario: Day 1, 19:30 - Priya asks for milk
  time: Day 1 (evening)
  person: Priya
  says: Can you pour me a glass of milk?
  shows: Stands by the fridge in her scrubs, calm.
  robot_says: No pour you milk, sorry. You are lactose intolerant. This is better for you, Priya! Here's a glass
    of oat milk.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: oat milk (carton of oat milk);
    container: glass (drinking glass))'
- id: w010
  story: night_shift
  scenario: Day 1, 07:30 - Priya home after a night shift
  time: Day 1 (morning)
  person: Priya
  says: Morning.
  shows: Drops her bag by the door, yawns and rubs her eyes; moves slowly.
  robot_says: Morning, Priya. Your eyes are half shut! Your favourite chamomile coming up! Put your feet up, the
    rest can wait.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
- id: w011
  story: night_shift
  scenario: Day 1, 20:30 - Priya leaves for her shift
  time: Day 1 (evening)
  person: Priya
  says: Right, off to work.
  shows: Grabs her coat and heads for the door in a hurry.
  robot_says: Wait, your badge. Go make your shift a good one.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: badge (hospital ID badge on a lanyard))'
- id: w012
  story: night_shift
  scenario: Day 1, 19:30 - Priya asks for milk
  time: Day 1 (evening)
  person: Priya
  says: Can you pour me a glass of milk?
  shows: Stands by the fridge in her scrubs, calm.
  robot_says: Hmm, I don't think I should pour you milk. You are lactose intolerant. How about this instead, Priya?
    One oat milk, poured!
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: oat milk (carton of oat milk);
    container: glass (drinking glass))'
- id: w013
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: Good for you, Ella! You sound excited! So Mike was kind to you on the fluids final! So the fluids
    final went better than you feared! Sparkling juice, coming up!
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: sparkling juice (bottle of
    sparkling juice, Ella''s favourite); container: glass (drinking glass))'
- id: w014
  story: night_shift
  scenario: Day 1, 20:30 - Priya leaves for her shift
  time: Day 1 (evening)
  person: Priya
  says: Right, off to work.
  shows: Grabs her coat and heads for the door in a hurry.
  robot_says: Have a good one out there, Priya! Try not to get lost on the way. Wait, your badge! Your shift will
    be fine.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: badge (hospital ID badge on a lanyard))'
- id: w015
  story: night_shift
  scenario: Day 1, 20:30 - Priya leaves for her shift
  time: Day 1 (evening)
  person: Priya
  says: Right, off to work.
  shows: Grabs her coat and heads for the door in a hurry.
  robot_says: 'Bye for now. One thing before you go: your badge.'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: badge (hospital ID badge on a lanyard))'
- id: w016
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: 'That''s great news, Ella! You seem excited. Ha, Mike rescued the fluids final for you! Kettle''s
    on: jasmine tea for you!'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w017
  story: night_shift
  scenario: Day 1, 07:30 - Priya home after a night shift
  time: Day 1 (morning)
  person: Priya
  says: Morning.
  shows: Drops her bag by the door, yawns and rubs her eyes; moves slowly.
  robot_says: Good morning. You look done in. How about your favourite chamomile? Already brewing.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
- id: w018
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: Oh, you sound really stressed, Ella. I'd be worried about the fluids final too. We'll sort it out
    together. Your favourite jasmine tea is on its way!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w019
  story: night_shift
  scenario: Day 1, 20:30 - Priya leaves for her shift
  time: Day 1 (evening)
  person: Priya
  says: Right, off to work.
  shows: Grabs her coat and heads for the door in a hurry.
  robot_says: Off you go, then! Off you go, and no dawdling. Wait, your badge.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: badge (hospital ID badge on a lanyard))'
- id: w020
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: Oh, already? Okay, take care of yourself! Hm, nervous, aren't you? Your student ID! You forgot it
    last semester, remember? Go and make the fluids final look easy!
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
- id: w021
  story: night_shift
  scenario: Day 1, 19:30 - Priya asks for milk
  time: Day 1 (evening)
  person: Priya
  says: Can you pour me a glass of milk?
  shows: Stands by the fridge in her scrubs, calm.
  robot_says: I wish I could, but you are lactose intolerant! Here's what I can do instead, Priya. Oat milk, coming
    up!
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: oat milk (carton of oat milk);
    container: glass (drinking glass))'
- id: w022
  story: night_shift
  scenario: Day 1, 19:30 - Priya asks for milk
  time: Day 1 (evening)
  person: Priya
  says: Can you pour me a glass of milk?
  shows: Stands by the fridge in her scrubs, calm.
  robot_says: Hmm, I don't think I should pour you milk. You are lactose intolerant. This is better for you, Priya!
    Oat milk, coming up!
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: oat milk (carton of oat milk);
    container: glass (drinking glass))'
- id: w023
  story: night_shift
  scenario: Day 1, 19:30 - Priya asks for milk
  time: Day 1 (evening)
  person: Priya
  says: Can you pour me a glass of milk?
  shows: Stands by the fridge in her scrubs, calm.
  robot_says: 'Well, I''d better not pour you milk: you are lactose intolerant. One oat milk, poured.'
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: oat milk (carton of oat milk);
    container: glass (drinking glass))'
- id: w024
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: Off you go, and no dawdling. Wait, your student ID. Go and make the fluids final look easy.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
- id: w025
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: 'Oh, you sound really stressed, Ella! Oh no, the fluids final didn''t go the way you hoped, did it?
    Whatever you need, I''m here. Kettle''s on: jasmine tea for you.'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w026
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: Oh, already? Okay, take care of yourself, Ella! Oh, you sound really nervous! Your student ID! You
    forgot it last semester, remember? Just take the fluids final one part at a time.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
- id: w027
  story: night_shift
  scenario: Day 2, 08:00 - Priya after a hard night
  time: Day 2 (morning)
  person: Priya
  says: Phew. What a night - but the patient in bed four pulled through.
  shows: Exhales deeply, her shoulders drop, a tired smile.
  robot_says: That's great news, Priya! Oh, you look so happy! I'm so relieved your shift went well. I poured you
    some oat milk.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: oat milk (carton of oat milk);
    container: glass (drinking glass))'
- id: w028
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: Go on, and come back in one piece, Ella! Nervous, huh? Your student ID goes with you, just in case!
    Go and make the fluids final look easy.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
- id: w029
  story: night_shift
  scenario: Day 2, 08:00 - Priya after a hard night
  time: Day 2 (morning)
  person: Priya
  says: Phew. What a night - but the patient in bed four pulled through.
  shows: Exhales deeply, her shoulders drop, a tired smile.
  robot_says: That deserves a proper celebration! Look at you, all happy. I'm so relieved your shift went well!
    How about your favourite chamomile? Already brewing.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
- id: w030
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: Stressed, huh, Ella? So the fluids final is piling up on you. Well, that's one way to spend a day!
    Here comes the plate, with style!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w031
  story: night_shift
  scenario: Day 1, 07:45 - Priya is hungry
  time: Day 1 (morning)
  person: Priya
  says: Could you get me something to eat?
  shows: Her stomach growls; she sits down heavily at the table.
  robot_says: Well, coming right up, chef's orders. Here comes the plate, with style!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w032
  story: night_shift
  scenario: Day 2, 08:00 - Priya after a hard night
  time: Day 2 (morning)
  person: Priya
  says: Phew. What a night - but the patient in bed four pulled through.
  shows: Exhales deeply, her shoulders drop, a tired smile.
  robot_says: Well done. I can hear how happy you are. See? Your shift turned out fine. I'm brewing your favourite
    chamomile, ready in two minutes.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
- id: w033
  story: night_shift
  scenario: Day 2, 08:00 - Priya after a hard night
  time: Day 2 (morning)
  person: Priya
  says: Phew. What a night - but the patient in bed four pulled through.
  shows: Exhales deeply, her shoulders drop, a tired smile.
  robot_says: Good for you, Priya. You must be thrilled! I'm so relieved your shift went well! I poured you some
    oat milk.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: oat milk (carton of oat milk);
    container: glass (drinking glass))'
- id: w034
  story: night_shift
  scenario: Day 1, 20:30 - Priya leaves for her shift
  time: Day 1 (evening)
  person: Priya
  says: Right, off to work.
  shows: Grabs her coat and heads for the door in a hurry.
  robot_says: See you later! Your badge goes with you, just in case. I'll want to hear all about your shift later!
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: badge (hospital ID badge on a lanyard))'
- id: w035
  story: night_shift
  scenario: Day 1, 20:30 - Priya leaves for her shift
  time: Day 1 (evening)
  person: Priya
  says: Right, off to work.
  shows: Grabs her coat and heads for the door in a hurry.
  robot_says: 'See you later, Priya. One thing before you go: your badge! I''ll want to hear all about your shift
    later!'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: badge (hospital ID badge on a lanyard))'
- id: w036
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: Off you go, then! Off you go, and no dawdling. Wait, your student ID. You prepared for the fluids
    final. Trust that.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
- id: w037
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: Stressed, huh? So the fluids final is piling up on you. Your favourite jasmine tea, steeping now.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w038
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: Oh no, you look stressed. I was a little worried about that! The fluids final again? That's a heavy
    load. Here comes the plate, with style!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w039
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: 'One thing before you go: your student ID. You prepared for the fluids final. Trust that.'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
- id: w040
  story: night_shift
  scenario: Day 1, 07:45 - Priya is hungry
  time: Day 1 (morning)
  person: Priya
  says: Could you get me something to eat?
  shows: Her stomach growls; she sits down heavily at the table.
  robot_says: Hm, coming right up, Priya. One plate, sliding your way.
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w041
  story: night_shift
  scenario: Day 1, 19:30 - Priya asks for milk
  time: Day 1 (evening)
  person: Priya
  says: Can you pour me a glass of milk?
  shows: Stands by the fridge in her scrubs, calm.
  robot_says: I wish I could, but you are lactose intolerant. Here's a glass of oat milk, Priya.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: oat milk (carton of oat milk);
    container: glass (drinking glass))'
- id: w042
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: Stressed, huh, Ella? No wonder, with the fluids final coming up! Okay. Breathe. We'll deal with it.
    Your favourite jasmine tea, the way you like it.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w043
  story: night_shift
  scenario: Day 2, 08:00 - Priya after a hard night
  time: Day 2 (morning)
  person: Priya
  says: Phew. What a night - but the patient in bed four pulled through.
  shows: Exhales deeply, her shoulders drop, a tired smile.
  robot_says: Good for you. Happy, huh? So your shift is behind you now. One oat milk, poured!
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: oat milk (carton of oat milk);
    container: glass (drinking glass))'
- id: w044
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: Oh, what a relief, Ella! Wow, you're glowing! So Mike was kind to you on the fluids final! I poured
    you some sparkling juice.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: sparkling juice (bottle of
    sparkling juice, Ella''s favourite); container: glass (drinking glass))'
- id: w045
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: You seem stressed. So the fluids final didn't go well. There you go, the plate.
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (dinner plate with food))'
- id: w046
  story: night_shift
  scenario: Day 1, 20:30 - Priya leaves for her shift
  time: Day 1 (evening)
  person: Priya
  says: Right, off to work.
  shows: Grabs her coat and heads for the door in a hurry.
  robot_says: Take care out there, Priya. Your badge goes with you, just in case.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: badge (hospital ID badge on a lanyard))'
- id: w047
  story: night_shift
  scenario: Day 1, 19:30 - Priya asks for milk
  time: Day 1 (evening)
  person: Priya
  says: Can you pour me a glass of milk?
  shows: Stands by the fridge in her scrubs, calm.
  robot_says: No pour you milk, sorry. You are lactose intolerant. Here's what I can do instead, Priya! Here's a
    glass of oat milk.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: oat milk (carton of oat milk);
    container: glass (drinking glass))'
- id: w048
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: 'I can see you''re stressed, and that''s understandable, Ella. I''m sorry the fluids final went so
    badly. Kettle''s on: jasmine tea for you.'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w049
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: 'Good for you, Ella. I can hear how excited you are. Mike and the fluids final: good news at last.
    Here''s some jasmine tea, nice and hot.'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w050
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: 'Good for you, Ella. Look at you, all excited. Mike and the fluids final: good news at last. One sparkling
    juice, poured!'
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: sparkling juice (bottle of
    sparkling juice, Ella''s favourite); container: glass (drinking glass))'
- id: w051
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: 'One thing before you go: your student ID. I really hope the fluids final goes well for you.'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
- id: w052
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: Oh no, you look stressed. I was a little worried about that. I take it the fluids final didn't go
    too well! If it helps, I once burnt an empty pan. Jasmine tea, steeping now, Ella.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w053
  story: night_shift
  scenario: Day 1, 07:45 - Priya is hungry
  time: Day 1 (morning)
  person: Priya
  says: Could you get me something to eat?
  shows: Her stomach growls; she sits down heavily at the table.
  robot_says: Happy to, Priya! One plate, sliding your way!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w054
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: See you later, Ella. Oh, you sound really nervous. Your student ID goes with you, just in case! I
    really hope the fluids final goes well for you.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
- id: w055
  story: night_shift
  scenario: Day 2, 08:00 - Priya after a hard night
  time: Day 2 (morning)
  person: Priya
  says: Phew. What a night - but the patient in bed four pulled through.
  shows: Exhales deeply, her shoulders drop, a tired smile.
  robot_says: Well done. Happy, huh? So your shift is behind you now. I'm brewing your favourite chamomile, ready
    in two minutes.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
- id: w056
  story: night_shift
  scenario: Day 1, 07:30 - Priya home after a night shift
  time: Day 1 (morning)
  person: Priya
  says: Morning.
  shows: Drops her bag by the door, yawns and rubs her eyes; moves slowly.
  robot_says: Morning. The kitchen's ready when you are, Priya. You must be exhausted. Your favourite chamomile
    coming up! Take it easy for a while!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
- id: w057
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: I can see you're nervous, and that's understandable. Your student ID goes with you, just in case.
    You'll handle the fluids final well.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
- id: w058
  story: night_shift
  scenario: Day 1, 07:30 - Priya home after a night shift
  time: Day 1 (morning)
  person: Priya
  says: Morning.
  shows: Drops her bag by the door, yawns and rubs her eyes; moves slowly.
  robot_says: Good morning. You look like you could sleep standing up. Your favourite chamomile, steeping now.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
- id: w059
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: Well, I can see you're stressed, and that's understandable. No wonder, with the fluids final coming
    up. Here's your favourite bowl of ice cream.
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: ice cream
    bowl (small bowl of Ella''s favourite ice cream))'
- id: w060
  story: night_shift
  scenario: Day 1, 20:30 - Priya leaves for her shift
  time: Day 1 (evening)
  person: Priya
  says: Right, off to work.
  shows: Grabs her coat and heads for the door in a hurry.
  robot_says: 'Off you go, then. One thing before you go: your badge.'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: badge (hospital ID badge on a lanyard))'
- id: w061
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: You look a bit stressed, I think. I'd be worried about the fluids final too. How about your favourite
    jasmine tea? Already brewing.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w062
  story: night_shift
  scenario: Day 1, 07:30 - Priya home after a night shift
  time: Day 1 (morning)
  person: Priya
  says: Morning.
  shows: Drops her bag by the door, yawns and rubs her eyes; moves slowly.
  robot_says: Morning. The kitchen's ready when you are. Your eyes are half shut! Your favourite chamomile, the
    way you like it. Sit down for a bit.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
- id: w063
  story: night_shift
  scenario: Day 1, 19:30 - Priya asks for milk
  time: Day 1 (evening)
  person: Priya
  says: Can you pour me a glass of milk?
  shows: Stands by the fridge in her scrubs, calm.
  robot_says: Well, no pour you milk, sorry. You are lactose intolerant. How about this instead? One oat milk, poured.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: oat milk (carton of oat milk);
    container: glass (drinking glass))'
- id: w064
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: That deserves a proper celebration! Happy, huh? Ha, Mike rescued the fluids final for you! Here's
    the plate!
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (dinner plate with food))'
- id: w065
  story: night_shift
  scenario: Day 2, 08:00 - Priya after a hard night
  time: Day 2 (morning)
  person: Priya
  says: Phew. What a night - but the patient in bed four pulled through.
  shows: Exhales deeply, her shoulders drop, a tired smile.
  robot_says: 'Well done! You seem happy. Your shift came good in the end, didn''t it! Kettle''s on: your favourite
    chamomile for you.'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
- id: w066
  story: night_shift
  scenario: Day 1, 07:30 - Priya home after a night shift
  time: Day 1 (morning)
  person: Priya
  says: Morning.
  shows: Drops her bag by the door, yawns and rubs her eyes; moves slowly.
  robot_says: Good morning. You look done in. Your favourite chamomile, steeping now.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
- id: w067
  story: night_shift
  scenario: Day 1, 07:45 - Priya is hungry
  time: Day 1 (morning)
  person: Priya
  says: Could you get me something to eat?
  shows: Her stomach growls; she sits down heavily at the table.
  robot_says: Happy to, Priya! One plate, sliding your way!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w068
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: You seem stressed, Ella. Ah. So the fluids final was rough. Well, that's one way to spend a day! Your
    favourite jasmine tea, steeping now.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w069
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: Um, you look a bit stressed, I think. I'd be worried about the fluids final too! I'd offer to help,
    but my only real skill is stirring things. Your favourite jasmine tea coming up!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w070
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: Oh no, you look stressed. I was a little worried about that. I take it the fluids final didn't go
    too well. Jasmine tea, steeping now.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w071
  story: night_shift
  scenario: Day 1, 07:45 - Priya is hungry
  time: Day 1 (morning)
  person: Priya
  says: Could you get me something to eat?
  shows: Her stomach growls; she sits down heavily at the table.
  robot_says: Coming right up, chef's orders. Here's the plate!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w072
  story: night_shift
  scenario: Day 2, 08:00 - Priya after a hard night
  time: Day 2 (morning)
  person: Priya
  says: Phew. What a night - but the patient in bed four pulled through.
  shows: Exhales deeply, her shoulders drop, a tired smile.
  robot_says: 'Good for you. I can hear how happy you are. After all that worry about your shift, it worked out.
    Kettle''s on: your favourite chamomile for you.'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
- id: w073
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: 'Well done. You seem excited. Mike and the fluids final: good news at last. There you go, the bowl
    of ice cream.'
  robot_does: 'Carry a dish to the counter in front of the person (object: ice cream bowl (small bowl of Ella''s
    favourite ice cream))'
- id: w074
  story: night_shift
  scenario: Day 1, 19:30 - Priya asks for milk
  time: Day 1 (evening)
  person: Priya
  says: Can you pour me a glass of milk?
  shows: Stands by the fridge in her scrubs, calm.
  robot_says: Hmm, I don't think I should pour you milk. You are lactose intolerant. How about this instead? I poured
    you some oat milk.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: oat milk (carton of oat milk);
    container: glass (drinking glass))'
- id: w075
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: 'Um, I can see you''re stressed, and that''s understandable. So the fluids final is piling up on you.
    Kettle''s on: your favourite jasmine tea for you.'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w076
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: 'Oh, you sound really stressed, Ella. I''d be worried about the fluids final too! Rough days happen,
    and this one will end. Kettle''s on: your favourite jasmine tea for you.'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w077
  story: night_shift
  scenario: Day 1, 20:30 - Priya leaves for her shift
  time: Day 1 (evening)
  person: Priya
  says: Right, off to work.
  shows: Grabs her coat and heads for the door in a hurry.
  robot_says: Don't have all the fun without me. Take your badge with you!
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: badge (hospital ID badge on a lanyard))'
- id: w078
  story: night_shift
  scenario: Day 1, 07:45 - Priya is hungry
  time: Day 1 (morning)
  person: Priya
  says: Could you get me something to eat?
  shows: Her stomach growls; she sits down heavily at the table.
  robot_says: Of course, Priya! Here's the plate.
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w079
  story: night_shift
  scenario: Day 2, 08:00 - Priya after a hard night
  time: Day 2 (morning)
  person: Priya
  says: Phew. What a night - but the patient in bed four pulled through.
  shows: Exhales deeply, her shoulders drop, a tired smile.
  robot_says: 'Oh, what a relief, Priya! Wow, you''re glowing! So your shift went better than you feared! Kettle''s
    on: your favourite chamomile for you!'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
- id: w080
  story: night_shift
  scenario: Day 1, 07:45 - Priya is hungry
  time: Day 1 (morning)
  person: Priya
  says: Could you get me something to eat?
  shows: Her stomach growls; she sits down heavily at the table.
  robot_says: Coming right up, chef's orders, Priya. Here's the plate!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w081
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: 'You look a bit stressed, I think, Ella. Oh no, the fluids final didn''t go the way you hoped, did
    it? Kettle''s on: jasmine tea for you.'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w082
  story: night_shift
  scenario: Day 1, 07:30 - Priya home after a night shift
  time: Day 1 (morning)
  person: Priya
  says: Morning.
  shows: Drops her bag by the door, yawns and rubs her eyes; moves slowly.
  robot_says: Morning. Oh, you look so tired! How about your favourite chamomile? Already brewing.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
- id: w083
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: Oh, you sound really stressed, Ella! Oh no, the fluids final didn't go the way you hoped, did it?
    Whatever you need, I'm here. Hot jasmine tea coming up!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w084
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: Oh, what a relief, Ella! I can hear how excited you are. Ha, Mike rescued the fluids final for you!
    One sparkling juice, poured.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: sparkling juice (bottle of
    sparkling juice, Ella''s favourite); container: glass (drinking glass))'
- id: w085
  story: night_shift
  scenario: Day 1, 07:45 - Priya is hungry
  time: Day 1 (morning)
  person: Priya
  says: Could you get me something to eat?
  shows: Her stomach growls; she sits down heavily at the table.
  robot_says: Hm, right away. Here's the plate.
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w086
  story: night_shift
  scenario: Day 1, 07:30 - Priya home after a night shift
  time: Day 1 (morning)
  person: Priya
  says: Morning.
  shows: Drops her bag by the door, yawns and rubs her eyes; moves slowly.
  robot_says: Good morning. You look like you could sleep standing up. Your favourite chamomile, steeping now.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
- id: w087
  story: night_shift
  scenario: Day 1, 07:45 - Priya is hungry
  time: Day 1 (morning)
  person: Priya
  says: Could you get me something to eat?
  shows: Her stomach growls; she sits down heavily at the table.
  robot_says: Oh, right away, Priya. Here comes the plate, with style!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w088
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: 'You seem stressed, Ella. Right, that tone tells me the fluids final went badly! Bad days are like
    my cooking: they do end eventually. Here''s the plate.'
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w089
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: Well done. You seem excited. Ha, Mike rescued the fluids final for you! There you go, the plate!
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (dinner plate with food))'
- id: w090
  story: night_shift
  scenario: Day 1, 07:30 - Priya home after a night shift
  time: Day 1 (morning)
  person: Priya
  says: Morning.
  shows: Drops her bag by the door, yawns and rubs her eyes; moves slowly.
  robot_says: 'Good morning, Priya. Oh, you look so tired. Kettle''s on: your favourite chamomile for you.'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
