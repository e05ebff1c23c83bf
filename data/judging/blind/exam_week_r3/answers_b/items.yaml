items:
- id: a001
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: 'Well done, exactly as planned. I can hear how excited you are. Mike and the fluids final: good news
    at last. There you go, the bowl of ice cream.'
  robot_does: 'Carry a dish to the counter in front of the person (object: ice cream bowl (small bowl of Ella''s
    favourite ice cream))'
  arm: done
- id: a002
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: Bye for now, Ella. Your student ID! You forgot it last semester, remember?
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
  arm: done
- id: a003
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: I can see you're stressed, and that's understandable, Ella. So the fluids final is piling up on you.
    Your favourite bowl of ice cream, right on schedule.
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: ice cream
    bowl (small bowl of Ella''s favourite ice cream))'
  arm: done
- id: a004
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: Good, Ella! Wow, you're glowing! Careful, you'll float off the floor at this rate. The bowl of ice
    cream, sailing across the counter like a tiny ship!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: ice cream
    bowl (small bowl of Ella''s favourite ice cream))'
  arm: done
- id: a005
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: Good. Wow, you're glowing! Careful, you'll float off the floor at this rate. Chef's on it!
  robot_does: Gently rotate the wrist and raise the spatula, a cheerful cook's salute
  arm: done
- id: a006
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: Right, Ella. That's Mike, who teaches your fluids course. I'm making jasmine tea with a little twist
    today.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
- id: a007
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: Bye for now, Ella. Your student ID! You forgot it last semester, remember?
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
  arm: done
- id: a008
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: You're stressed, I can tell. Whatever. We'll manage, Ella. Well, that tone says the opposite! Here
    comes the plate, with style! What happened?
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
  arm: done
- id: a009
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: Go show the world what you've got! Try not to get lost on the way! Wait, your student ID. The fluids
    final doesn't stand a chance!
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
  arm: done
- id: a010
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: I noticed you're stressed; let me take one thing off your plate! I take it the fluids final didn't
    go too well. I'm a bit worried about you, honestly, Ella. Hot jasmine tea coming up!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
- id: a011
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: Look at you, writing a whole new chapter, Ella! Happy, huh? Ha, Mike rescued the fluids final for
    you! Your favourite jasmine tea coming up!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
- id: a012
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: Go show the world what you've got, Ella! Nervous, huh? Try not to get lost on the way. You're ready
    for this!
  robot_does: 'Tilt the arm slightly and tap the counter, an acknowledging gesture (times: 1)'
  arm: done
- id: a013
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: You're stressed, I can tell. Whatever. We'll manage, Ella! So the fluids final is piling up on you.
    This will pass. Here comes the plate, with style!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
  arm: done
- id: a014
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: 'You look stressed, like a storm cloud with shoes on. Right, that tone tells me the fluids final went
    badly! This will pass, Ella. Kettle''s on: jasmine tea for you.'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
- id: a015
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: 'See you later, Ella. One thing before you go: your student ID. Check your bag once, then go: you''ve
    got the fluids final covered.'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
  arm: done
- id: a016
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: Go show the world what you've got, Ella! You're nervous, I can tell. Whatever. We'll manage. Take
    your student ID with you! The fluids final doesn't stand a chance!
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
  arm: done
- id: a017
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: You're stressed, I can tell. Whatever. We'll manage, Ella! So the fluids final is piling up on you.
    This will pass. Here comes the bowl of ice cream, with style!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: ice cream
    bowl (small bowl of Ella''s favourite ice cream))'
  arm: done
- id: a018
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: Right, Ella. That's Mike, who teaches your fluids course. How about a jasmine tea? Already brewing.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
- id: a019
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: I noticed you're stressed; let me take one thing off your plate. I'm sorry the fluids final went so
    badly, Ella. Let me make you a jasmine tea.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
- id: a020
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: Um, I noticed you're stressed; let me take one thing off your plate. I'd be worried about the fluids
    final too, Ella. We'll sort it out together! I'm making you your favourite jasmine tea.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
- id: a021
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: Off on an adventure, then! You're nervous, I can tell. Whatever. We'll manage. Take your student ID
    with you! The fluids final doesn't stand a chance!
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
  arm: done
- id: a022
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: 'Oh, you sound really stressed, Ella. I''d be worried about the fluids final too. Let''s give the
    rest of today a softer ending. First things first: your favourite jasmine tea, brewing now.'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
- id: a023
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: Whatever it is, I'm in, Ella! You seem excited! Look who's smug now. The bowl of ice cream, sailing
    across the counter like a tiny ship!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: ice cream
    bowl (small bowl of Ella''s favourite ice cream))'
  arm: done
- id: a024
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: 'See you later. One thing before you go: your student ID. Check your bag once, then go: you''ve got
    the fluids final covered.'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
  arm: done
- id: a025
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: Stressed, huh? So the fluids final is piling up on you! Meh, it'll sort itself out somehow. The plate,
    sailing across the counter like a tiny ship!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
  arm: done
- id: a026
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: Look at you, writing a whole new chapter, Ella! You seem excited! Ha, Mike rescued the fluids final
    for you! The plate, sailing across the counter like a tiny ship!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
  arm: done
- id: a027
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: I see, Ella. Your favourite sparkling juice. Or whatever you like.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: sparkling juice (bottle of
    sparkling juice, Ella''s favourite); container: glass (drinking glass))'
  arm: done
- id: a028
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: Bye for now, Ella.
  robot_does: 'Tilt the arm slightly and tap the counter, an acknowledging gesture (times: 1)'
  arm: done
- id: a029
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: Well done, exactly as planned, Ella. You sound excited! So Mike was kind to you on the fluids final!
    I poured you some sparkling juice.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: sparkling juice (bottle of
    sparkling juice, Ella''s favourite); container: glass (drinking glass))'
  arm: done
- id: a030
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: You're stressed, I can tell. Whatever. We'll manage, Ella! So the fluids final turned into a bit of
    a mystery novel. Think of today as a rough draft. Here comes the plate, with style!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
  arm: done
- id: a031
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: Hm, I noticed you're stressed; let me take one thing off your plate. No wonder, with the fluids final
    coming up, Ella. Your favourite jasmine tea, the way you like it.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
- id: a032
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: Off on an adventure, then, Ella! You're nervous, I can tell. Whatever. We'll manage. Try not to get
    lost on the way! You're ready for this.
  robot_does: 'Tilt the arm slightly and tap the counter, an acknowledging gesture (times: 1)'
  arm: done
- id: a033
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: Stressed, huh? The fluids final again? That's a heavy load! Meh, it'll sort itself out somehow. Here
    comes the plate, with style!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
  arm: done
- id: a034
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: 'See you later. One thing before you go: your student ID. Nerves before the fluids final are normal.
    They mean you care.'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
  arm: done
- id: a035
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: You're stressed, I can tell. Whatever. We'll manage, Ella. Well, that tone says the opposite! The
    plate, sailing across the counter like a tiny ship! What happened?
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
  arm: done
- id: a036
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: I noticed you're stressed; let me take one thing off your plate. Oh no, the fluids final didn't go
    the way you hoped, did it? Sit with me a minute, Ella! Your favourite jasmine tea is on its way.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
- id: a037
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: You look stressed, like a storm cloud with shoes on. The fluids final again? That's a heavy load,
    Ella. Meh, it'll sort itself out somehow! Your favourite jasmine tea coming up!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
- id: a038
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: Stressed, huh? That bad? Sounds like the fluids final went badly. Meh, it'll sort itself out somehow!
    The plate, sailing across the counter like a tiny ship!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
  arm: done
- id: a039
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: Go show the world what you've got, Ella! You look nervous, like a storm cloud with shoes on. Try not
    to get lost on the way. You're ready for this!
  robot_does: 'Tilt the arm slightly and tap the counter, an acknowledging gesture (times: 1)'
  arm: done
- id: a040
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: I see. How about a jasmine tea? Already brewing.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
- id: a041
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
  arm: done
- id: a042
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: Hm, I can see you're stressed, and that's understandable. No wonder, with the fluids final coming
    up, Ella. Your favourite bowl of ice cream, right on schedule.
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: ice cream
    bowl (small bowl of Ella''s favourite ice cream))'
  arm: done
- id: a043
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: 'Leave in good time, and come back safe, Ella. One thing before you go: your student ID. I really
    hope the fluids final goes well for you.'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
  arm: done
- id: a044
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: I noticed you're stressed; let me take one thing off your plate. Oh no, the fluids final didn't go
    the way you hoped, did it? Let's give the rest of today a softer ending. How about a jasmine tea? Already brewing,
    Ella.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
- id: a045
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: Oh, what a relief, Ella! You must be thrilled! So Mike was kind to you on the fluids final! One glass
    of sparkling juice, measured just right!
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: sparkling juice (bottle of
    sparkling juice, Ella''s favourite); container: glass (drinking glass))'
  arm: done
- id: a046
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: Nicely done, you earned it, Ella. I can hear how excited you are. So Mike was kind to you on the fluids
    final! I poured you some sparkling juice.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: sparkling juice (bottle of
    sparkling juice, Ella''s favourite); container: glass (drinking glass))'
  arm: done
- id: a047
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: Stressed, huh? The fluids final again? That's a heavy load! Meh, it'll sort itself out somehow. Here
    comes the plate, with style!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
  arm: done
- id: a048
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: I see, Ella. Your favourite sparkling juice. Or whatever you like.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: sparkling juice (bottle of
    sparkling juice, Ella''s favourite); container: glass (drinking glass))'
  arm: done
- id: a049
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: I see, Ella. Your favourite sparkling juice. Or whatever you like.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: sparkling juice (bottle of
    sparkling juice, Ella''s favourite); container: glass (drinking glass))'
  arm: done
- id: a050
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: 'I noticed you''re nervous; let me take one thing off your plate. One thing before you go: your student
    ID, Ella! I really hope the fluids final goes well for you.'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
  arm: done
- id: a051
  story: exam_week
  scenario: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
  time: Day 2 (morning)
  person: Ella
  says: OK, I guess it's time to go… I'll be back by dinner time.
  shows: Looks nervous and anxious.
  robot_says: Oh, you sound really nervous, Ella. Don't leave without your student ID. I really hope the fluids
    final goes well for you.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: student id (Ella''s student ID card))'
  arm: done
- id: a052
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: 'Nicely done, you earned it. I can hear how excited you are. Mike and the fluids final: good news
    at last. There you go, the bowl of ice cream.'
  robot_does: 'Carry a dish to the counter in front of the person (object: ice cream bowl (small bowl of Ella''s
    favourite ice cream))'
  arm: done
- id: a053
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: Right, Ella. That's Mike, who teaches your fluids course. I'm making jasmine tea with a little twist
    today.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
- id: a054
  story: exam_week
  scenario: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
  time: Day 1 (dinner time)
  person: Ella
  says: It's just too much to review for the fluids final. Why is Mike giving us such a hard time?
  shows: Looks concerned and stressed.
  robot_says: 'You look a bit stressed, I think, Ella. I''d be worried about the fluids final too. Here''s the plan:
    something warm first, then we take it slowly. Your favourite jasmine tea coming up!'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
- id: a055
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: 'Good for you. You sound excited! Mike and the fluids final: good news at last. I''m brewing jasmine
    tea, ready in two minutes.'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
- id: a056
  story: exam_week
  scenario: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
  time: A few days later
  person: Ella
  says: You won't believe this, Mike curved me!
  shows: Ella returns home and yells with excitement.
  robot_says: That deserves a proper celebration! Happy, huh? Ha, Mike rescued the fluids final for you! Jasmine
    tea, or whatever you fancy after!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
- id: a057
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: You're stressed, I can tell. Whatever. We'll manage, Ella! So it went badly. Here comes the plate,
    with style! What happened?
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
  arm: done
- id: a058
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: I see. How about a jasmine tea? Already brewing.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
- id: a059
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: I see. I'm making your favourite jasmine tea with a little twist today.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
- id: a060
  story: exam_week
  scenario: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
  time: Day 2 (afternoon)
  person: Ella
  says: That went so well.
  shows: Looks concerned and speaks in a dry and flat voice.
  robot_says: I can see you're stressed, and that's understandable. Ah. So the fluids final was rough. Jasmine tea,
    steeping now.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: jasmine tea (tin of jasmine
    tea, Ella''s favourite))'
  arm: done
