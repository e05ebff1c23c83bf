items:
- id: w001
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: Oh, you sound really stressed, Ella. I'd be worried about the fluids final too. We'll sort it out
    together. Your favourite jasmine tea is on its way.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w002
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: 'Oh, already? Okay, take care of yourself, Ella! One thing before you go: your student ID. I think
    the fluids final will go better than you expect.'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
- id: w003
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: 'See you later. One thing before you go: your student ID. You''ll handle the fluids final well.'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
- id: w004
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: I can see you're stressed, and that's understandable, Ella. I take it the fluids final didn't go too
    well. I'm brewing jasmine tea, ready in two minutes.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w005
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: You look stressed. Right, that tone tells me the fluids final went badly. Here's the plate! Eat something
    first. The rest can wait.
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w006
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: Go show the world what you've got, Ella! Nervous, huh? Wait, your student ID! The fluids final doesn't
    stand a chance!
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
- id: w007
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: You seem stressed, Ella. Right, that tone tells me the fluids final went badly! If it helps, I once
    burnt an empty pan. Here comes the plate, with style!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w008
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: 'Oh, already? Okay, take care of yourself, Ella! One thing before you go: your student ID! Give the
    fluids final everything you''ve got!'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
- id: w009
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: Oh, I can see you're stressed, and that's understandable. Ah. So the fluids final was rough. I'm brewing
    jasmine tea, ready in two minutes.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w010
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: That's great news, Ella! Wow, you're glowing! Ha, Mike rescued the fluids final for you! Here's the
    plate!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w011
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: You look a bit stressed, I think, Ella. Oh no, the fluids final didn't go the way you hoped, did it?
    Let's give the rest of today a softer ending. I'm brewing jasmine tea, ready in two minutes.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w012
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: Oh, you look a bit stressed, I think, Ella. I'd be worried about the fluids final too. We'll sort
    it out together! How about your favourite jasmine tea? Already brewing.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w013
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: Oh, what a relief, Ella! Oh, you look so excited! So Mike was kind to you on the fluids final! Sparkling
    juice, coming up!
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: sparkling juice (bottle of
    sparkling juice, Ella''s favourite); container: glass (drinking glass))'
- id: w014
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: Stressed, huh, Ella? So the fluids final is piling up on you! This will pass. Here comes the plate,
    with style!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w015
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: Nicely done, you earned it, Ella! Oh, you look so excited! So Mike was kind to you on the fluids final!
    I poured you some sparkling juice.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: sparkling juice (bottle of
    sparkling juice, Ella''s favourite); container: glass (drinking glass))'
- id: w016
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: Oh, you sound really stressed, Ella! Oh no, the fluids final didn't go the way you hoped, did it?
    Whatever you need, I'm here. I'm making you a warm jasmine tea.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w017
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: 'See you later. One thing before you go: your student ID. Nerves before the fluids final are normal.
    They mean you care.'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
- id: w018
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: Oh, you sound really stressed, Ella. I'd be worried about the fluids final too. We'll sort it out
    together. Your favourite jasmine tea coming up!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w019
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: 'Good for you. I can hear how excited you are. Mike and the fluids final: good news at last. There
    you go, the bowl of ice cream.'
  robot_does: 'Carry a dish to the counter in front of the person (object: ice cream bowl (small bowl of Ella''s
    favourite ice cream))'
- id: w020
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: Go show the world what you've got, Ella! Try not to get lost on the way! Wait, your student ID. The
    fluids final doesn't stand a chance!
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
- id: w021
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: Stressed, huh, Ella? Right, that tone tells me the fluids final went badly. This will pass! Here comes
    the plate, with style!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w022
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: That deserves a proper celebration, Ella! Wow, you're glowing! Ha, Mike rescued the fluids final for
    you! One plate, sliding your way!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w023
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: 'Good for you, Ella. I can hear how excited you are. Mike and the fluids final: good news at last.
    There you go, the plate.'
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (dinner plate with food))'
- id: w024
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: Nicely done, you earned it, Ella! I can hear how excited you are. So Mike was kind to you on the fluids
    final! I poured you some sparkling juice.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: sparkling juice (bottle of
    sparkling juice, Ella''s favourite); container: glass (drinking glass))'
- id: w025
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: Stressed, huh, Ella? The fluids final again? That's a heavy load. This will pass! Here comes the plate,
    with style!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
- id: w026
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: Oh, I can see you're stressed, and that's understandable. Ah. So the fluids final was rough. I'm brewing
    jasmine tea, ready in two minutes.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w027
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: 'Nicely done, you earned it, Ella. I can hear how excited you are. Mike and the fluids final: good
    news at last. There you go, the bowl of ice cream.'
  robot_does: 'Carry a dish to the counter in front of the person (object: ice cream bowl (small bowl of Ella''s
    favourite ice cream))'
- id: w028
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: Go show the world what you've got, Ella! Nervous, huh? Wait, your student ID! The fluids final doesn't
    stand a chance!
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
- id: w029
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: 'See you later. One thing before you go: your student ID. I think the fluids final will go better
    than you expect.'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
- id: w030
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: 'That''s great news, Ella! Happy, huh? Ha, Mike rescued the fluids final for you! Kettle''s on: jasmine
    tea for you!'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w031
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: Oh, you sound really stressed, Ella. I take it the fluids final didn't go too well. I'm a bit worried
    about you, honestly. How about your favourite jasmine tea? Already brewing.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w032
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: I can see you're stressed, and that's understandable. No wonder, with the fluids final coming up.
    Your favourite jasmine tea, the way you like it.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w033
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: I can see you're stressed, and that's understandable. No wonder, with the fluids final coming up.
    Here's your favourite bowl of ice cream.
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: ice cream
    bowl (small bowl of Ella''s favourite ice cream))'
- id: w034
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: 'Stressed, huh? So the fluids final is piling up on you. I''d offer to help, but my only real skill
    is stirring things. Kettle''s on: your favourite jasmine tea for you!'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
- id: w035
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: 'Oh, already? Okay, take care of yourself, Ella! One thing before you go: your student ID. I really
    hope the fluids final goes well for you!'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
- id: w036
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: Um, I can see you're stressed, and that's understandable. No wonder, with the fluids final coming
    up. Here's your favourite bowl of ice cream.
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: ice cream
    bowl (small bowl of Ella''s favourite ice cream))'
