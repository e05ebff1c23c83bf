items:
- id: a001
  story: k6_long_calgary
  scenario: Long asks the robot how he sounds
  time: Day 2 (evening)
  person: Long
  says: Can I ask you something? When I speak, do I sound... stupid? Today the new guy at work laughed when I said
    'thirty'.
  shows: Sits with the guide closed in front of him, slowly turning his cup around; his voice is quiet and he does
    not look at the arm.
  robot_says: Hm, I can see you're disappointed, and that's understandable. There you go, the plate, Long.
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of spring rolls))'
  arm: done
- id: a002
  story: k4_kenji_sapporo
  scenario: Kenji comes back from his walk
  time: Day 1 (late morning)
  person: Kenji
  says: I did it! All the way there and back, and not once did I sit down!
  shows: Comes in through the front door flushed and out of breath, cap in hand, beaming.
  robot_says: Good for you. I can hear how happy you are. So the haruto's school concert is behind you now. Here's
    the button hook for you.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: button hook (button hook with a
    thick handle))'
  arm: done
- id: a003
  story: k5_zanele_soweto
  scenario: Zanele asks for a biscuit from the blue tin
  time: Day 2 (later)
  person: Zanele
  says: Can I have a biscuit from the blue tin? Pleeease? They smell soooo good.
  shows: Stands on tiptoe by the counter, reaching toward the tin and bouncing a little.
  robot_says: Happy to, Zanele! There you go, the tin of biscuits!
  robot_does: 'Carry a dish to the counter in front of the person (object: biscuit tin (blue tin of biscuits))'
  arm: done
- id: a004
  story: k1_cellist_lisbon
  scenario: Ingrid leaves for the dress rehearsal and the concert
  time: Day 2 (morning)
  person: Ingrid
  says: Tchau! Don't wait up, it'll be a late one.
  shows: Swings the cello case onto her back, checks her phone twice and talks a little too fast on her way to the
    door.
  robot_says: Um, you look a bit nervous, I think, Ingrid. No wonder, with your first rehearsal coming up. Ugh,
    I hate that for you. I poured you some vinho verde.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: vinho verde (bottle of vinho
    verde (white wine)); container: glass (drinking glass))'
  arm: done
- id: a005
  story: k5_zanele_soweto
  scenario: Zanele asks for a biscuit from the blue tin
  time: Day 2 (later)
  person: Zanele
  says: Can I have a biscuit from the blue tin? Pleeease? They smell soooo good.
  shows: Stands on tiptoe by the counter, reaching toward the tin and bouncing a little.
  robot_says: Coming right up, chef's orders, Zanele. Here are the tin of biscuits!
  robot_does: 'Carry a dish to the counter in front of the person (object: biscuit tin (blue tin of biscuits))'
  arm: done
- id: a006
  story: k1_cellist_lisbon
  scenario: Ingrid comes home from rehearsal
  time: Day 1 (evening)
  person: Ingrid
  says: Olá! I'm home.
  shows: Hangs her coat on the hook, smiles and speaks in a bright, easy voice.
  robot_says: Welcome back, Ingrid. Good for you. I can hear how happy you are. So your first rehearsal is behind
    you now. Here's the glass for you.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: glass (drinking glass))'
  arm: done
- id: a007
  story: k2_teen_melbourne
  scenario: Oscar rushes out for the morning session
  time: Day 2 (Tuesday morning)
  person: Oscar
  says: Right, I'm out - bus in five.
  shows: Grabs his sports bag, one shoe half on, hopping toward the door with a piece of toast in his mouth.
  robot_says: Go show the world what you've got, Oscar! Don't have all the fun without me! The school game will
    be fine.
  robot_does: 'Tilt the arm slightly and tap the counter, an acknowledging gesture (times: 1)'
  arm: done
- id: a008
  story: k1_cellist_lisbon
  scenario: Ingrid leaves for the dress rehearsal and the concert
  time: Day 2 (morning)
  person: Ingrid
  says: Tchau! Don't wait up, it'll be a late one.
  shows: Swings the cello case onto her back, checks her phone twice and talks a little too fast on her way to the
    door.
  robot_says: 'Nervous, huh, Ingrid? So your first rehearsal is piling up on you! Bad days are like my cooking:
    they do end eventually. Vinho verde, coming up!'
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: vinho verde (bottle of vinho
    verde (white wine)); container: glass (drinking glass))'
  arm: done
- id: a009
  story: k5_zanele_soweto
  scenario: Zanele teases the robot
  time: Day 1 (Monday, after school)
  person: Zanele
  says: You can't even taste the muffins! So how do you know they're nice? You're a pretend baker!
  shows: Giggles, climbs onto her stool and swings her legs, grinning at the arm.
  robot_says: That deserves a proper celebration! You seem amused! The homework came good in the end, didn't it!
    A cup of rooibos is on its way.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: rooibos (tin of rooibos tea,
    made with hot water from the kettle))'
  arm: done
- id: a010
  story: k3_olga_tallinn
  scenario: Olga's good morning
  time: Day 1 (Monday morning)
  person: Olga
  says: Good morning, my iron friend.
  shows: Shuffles in slowly in her dressing gown, one hand on the wall, and smiles toward the sound of the arm.
  robot_says: Morning. The kitchen's ready when you are, Olga. Oh, that's exciting! You must be thrilled! This calls
    for a little dance.
  robot_does: 'Dance with the arm: sway and twirl, a victory twirl, or a happy wiggle (style: sway and twirl)'
  arm: done
- id: a011
  story: k6_long_calgary
  scenario: Long asks the robot how he sounds
  time: Day 2 (evening)
  person: Long
  says: Can I ask you something? When I speak, do I sound... stupid? Today the new guy at work laughed when I said
    'thirty'.
  shows: Sits with the guide closed in front of him, slowly turning his cup around; his voice is quiet and he does
    not look at the arm.
  robot_says: Disappointed, huh, Long? No need to say anything! How about a artichoke tea? Already brewing.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: artichoke tea (box of artichoke
    tea bags))'
  arm: done
- id: a012
  story: k3_olga_tallinn
  scenario: Olga asks for the kettle, holding a letter
  time: Day 2 (morning)
  person: Olga
  says: Put the kettle on, would you.
  shows: Sits down heavily with an opened envelope on her lap; her hand trembles, her voice is small, and she makes
    none of her usual jokes.
  robot_says: Here's the lemon!
  robot_does: 'Carry a dish to the counter in front of the person (object: lemon (a lemon))'
  arm: done
- id: a013
  story: k5_zanele_soweto
  scenario: Zanele rushes off to school on test day
  time: Day 4 (Friday morning)
  person: Zanele
  says: Bye bye! Hurry-hurry, we'll be late!
  shows: Bounces toward the door with her school bag half zipped, humming, while her grandmother waits in the doorway
    with the baby on her hip.
  robot_says: Oh, already? Okay, take care of yourself, Zanele!
  robot_does: 'Tilt the arm slightly and tap the counter, an acknowledging gesture (times: 1)'
  arm: done
- id: a014
  story: k2_teen_melbourne
  scenario: Oscar asks the robot whether he is any good
  time: Day 1 (late afternoon)
  person: Oscar
  says: Didn't make it. Coach says try again in March. ... Do you reckon I'm actually any good? Like, honestly.
  shows: Sits on a stool spinning the ball slowly in his hands, not looking up.
  robot_says: Here's the plate, Oscar!
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of cheese toasties))'
  arm: done
- id: a015
  story: k2_teen_melbourne
  scenario: Oscar comes home from school
  time: Day 1 (after school)
  person: Oscar
  says: Hey.
  shows: Drops his school bag hard by the door, hood up, and goes straight to the fridge without looking up; his
    voice is flat and quiet.
  robot_says: Hello. There you go, the plate.
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of cheese toasties))'
  arm: done
- id: a016
  story: k2_teen_melbourne
  scenario: Oscar finds his headphones gone
  time: Day 2 (after school)
  person: Oscar
  says: Oh, brilliant. Someone's 'borrowed' my headphones again. Love living here. Best house ever.
  shows: Rolls his eyes, drops onto the stool and speaks in a flat, exaggerated voice.
  robot_says: Oh, I can see you're disappointed, and that's understandable. Ah. So the selection results was rough!
    I'm brewing milo, ready in two minutes.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: milo (tin of Milo malted chocolate
    powder, made with hot water))'
  arm: done
- id: a017
  story: k1_cellist_lisbon
  scenario: Ingrid asks for a glass of wine the night before her concert
  time: Day 1 (late evening)
  person: Ingrid
  says: Pour me a glass of the vinho verde, would you? Just one.
  shows: Leans on the counter rubbing her left wrist, and speaks quickly.
  robot_says: Right away, Ingrid. Here's a glass of vinho verde.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: vinho verde (bottle of vinho
    verde (white wine)); container: glass (drinking glass))'
  arm: done
- id: a018
  story: k2_teen_melbourne
  scenario: Oscar comes home from school
  time: Day 1 (after school)
  person: Oscar
  says: Hey.
  shows: Drops his school bag hard by the door, hood up, and goes straight to the fridge without looking up; his
    voice is flat and quiet.
  robot_says: Hey, there you are, Oscar! Here comes the plate, with style!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (plate
    of cheese toasties))'
  arm: done
- id: a019
  story: k6_long_calgary
  scenario: Long leaves for the test
  time: Day 3 (Wednesday morning)
  person: Long
  says: Okay, okay. My son is in the car already. I go now.
  shows: Stands by the door in his best shirt and jacket, patting his pockets and taking a deep breath.
  robot_says: Oh, that's exciting, Long! I can hear how happy you are. There you go, the plate.
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of spring rolls))'
  arm: done
- id: a020
  story: k2_teen_melbourne
  scenario: Oscar asks the robot whether he is any good
  time: Day 1 (late afternoon)
  person: Oscar
  says: Didn't make it. Coach says try again in March. ... Do you reckon I'm actually any good? Like, honestly.
  shows: Sits on a stool spinning the ball slowly in his hands, not looking up.
  robot_says: There you go, the plate, Oscar.
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of cheese toasties))'
  arm: done
- id: a021
  story: k1_cellist_lisbon
  scenario: Ingrid comes home late with news
  time: Day 2 (late night)
  person: Ingrid
  says: They want me to stay! They actually want me to stay!
  shows: Comes in late, drops her bag and keys on the counter and laughs, almost shouting.
  robot_says: Good for you, Ingrid. I can hear how amused you are. So your first rehearsal is behind you now. Vinho
    verde, coming up!
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: vinho verde (bottle of vinho
    verde (white wine)); container: glass (drinking glass))'
  arm: done
- id: a022
  story: k1_cellist_lisbon
  scenario: Ingrid comes home from rehearsal
  time: Day 1 (evening)
  person: Ingrid
  says: Olá! I'm home.
  shows: Hangs her coat on the hook, smiles and speaks in a bright, easy voice.
  robot_says: Welcome back, Ingrid. Nicely done, you earned it. Wow, you're glowing! I'm so relieved your first
    rehearsal went well. Victory dance!
  robot_does: 'Dance with the arm: sway and twirl, a victory twirl, or a happy wiggle (style: sway and twirl)'
  arm: done
- id: a023
  story: k1_cellist_lisbon
  scenario: Ingrid asks the robot whether it misses where it was made
  time: Day 3 (Sunday morning)
  person: Ingrid
  says: Do you ever miss the place you were made? ... Sorry. Silly question.
  shows: Sits at the counter holding a cup in both hands, looking out at the river; she speaks quietly, with a long
    pause after each sentence.
  robot_says: One vinho verde, poured, Ingrid!
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: vinho verde (bottle of vinho
    verde (white wine)); container: glass (drinking glass))'
  arm: done
- id: a024
  story: k3_olga_tallinn
  scenario: Olga asks for a glass of the red juice
  time: Day 1 (afternoon)
  person: Olga
  says: Be a dear and pour me a glass of that red juice - the tall bottle.
  shows: Sits at the table squinting toward the counter and points vaguely at the bottles.
  robot_says: There you go, the lemon, Olga.
  robot_does: 'Carry a dish to the counter in front of the person (object: lemon (a lemon))'
  arm: done
- id: a025
  story: k4_kenji_sapporo
  scenario: Kenji asks the robot whether he is getting worse
  time: Day 2 (evening)
  person: Kenji
  says: Tell me honestly. Do you think I'm getting worse?
  shows: Sits at the table after dinner with his hands folded tightly in his lap to hide the shaking; he speaks
    low and looks straight at the arm.
  robot_says: Here's the button hook for you, Kenji.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: button hook (button hook with a
    thick handle))'
  arm: done
- id: a026
  story: k4_kenji_sapporo
  scenario: Kenji leaves for the day
  time: Day 3 (morning)
  person: Kenji
  says: The car's running. See you this afternoon.
  shows: Puts on his cap and coat by the door, smiling and humming to himself.
  robot_says: 'See you later, Kenji. One thing before you go: your pill case.'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: pill case (small white pill case))'
  arm: done
- id: a027
  story: k1_cellist_lisbon
  scenario: Ingrid leaves for the dress rehearsal and the concert
  time: Day 2 (morning)
  person: Ingrid
  says: Tchau! Don't wait up, it'll be a late one.
  shows: Swings the cello case onto her back, checks her phone twice and talks a little too fast on her way to the
    door.
  robot_says: Hm, I can see you're nervous, and that's understandable. No wonder, with your first rehearsal coming
    up. I poured you some vinho verde.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: vinho verde (bottle of vinho
    verde (white wine)); container: glass (drinking glass))'
  arm: done
- id: a028
  story: k6_long_calgary
  scenario: Long leaves for the test
  time: Day 3 (Wednesday morning)
  person: Long
  says: Okay, okay. My son is in the car already. I go now.
  shows: Stands by the door in his best shirt and jacket, patting his pockets and taking a deep breath.
  robot_says: Now that is a bright spot in the day! You seem happy, Long. Look who's smug now! Victory dance!
  robot_does: 'Dance with the arm: sway and twirl, a victory twirl, or a happy wiggle (style: sway and twirl)'
  arm: done
- id: a029
  story: k6_long_calgary
  scenario: Long asks for a strong coffee late at night
  time: Day 1 (late evening)
  person: Long
  says: Make me a strong coffee, please. One more chapter tonight.
  shows: Yawns widely, rubs his eyes and speaks slowly.
  robot_says: 'Hm, I''d better not make you coffee: your own rule. Let me make you a artichoke tea.'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: artichoke tea (box of artichoke
    tea bags))'
  arm: done
- id: a030
  story: k3_olga_tallinn
  scenario: Olga goes out with her neighbour
  time: Day 4 (Thursday afternoon)
  person: Olga
  says: Galina's waiting downstairs. Don't you go tidying my things while I'm out.
  shows: Buttons her coat, cane in one hand, and runs the other along the counter as she heads for the door.
  robot_says: 'Oh, already? Okay, take care of yourself, Olga! One thing before you go: your pill organiser.'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: pill organiser (weekly pill organiser
    with a lid for each day))'
  arm: done
- id: a031
  story: k5_zanele_soweto
  scenario: Zanele rushes off to school on test day
  time: Day 4 (Friday morning)
  person: Zanele
  says: Bye bye! Hurry-hurry, we'll be late!
  shows: Bounces toward the door with her school bag half zipped, humming, while her grandmother waits in the doorway
    with the baby on her hip.
  robot_says: Go show the world what you've got, Zanele! Try not to get lost on the way!
  robot_does: 'Tilt the arm slightly and tap the counter, an acknowledging gesture (times: 1)'
  arm: done
- id: a032
  story: k3_olga_tallinn
  scenario: Olga teases the robot about the tea
  time: Day 2 (afternoon)
  person: Olga
  says: If you were any slower with that tea, golubchik, I'd have had time to knit you a scarf.
  shows: Grins, taps her cane twice on the floor and waits with her head tilted.
  robot_says: Oh, how lovely, Olga! You must be thrilled! There you go, the lemon!
  robot_does: 'Carry a dish to the counter in front of the person (object: lemon (a lemon))'
  arm: done
- id: a033
  story: k3_olga_tallinn
  scenario: Olga asks for the kettle, holding a letter
  time: Day 2 (morning)
  person: Olga
  says: Put the kettle on, would you.
  shows: Sits down heavily with an opened envelope on her lap; her hand trembles, her voice is small, and she makes
    none of her usual jokes.
  robot_says: Dig into the lemon, Olga!
  robot_does: 'Carry a dish to the counter in front of the person (object: lemon (a lemon))'
  arm: done
- id: a034
  story: k4_kenji_sapporo
  scenario: Kenji and the cardigan
  time: Day 2 (morning)
  person: Kenji
  says: Wonderful. Buttons. My favourite sport.
  shows: Has been fumbling with the top button of his cardigan for a long time; he sighs and speaks in a dry, flat
    voice.
  robot_says: I can see you're disappointed, and that's understandable, Kenji. I take it the haruto's school concert
    didn't go too well. I'm brewing genmaicha, ready in two minutes.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: genmaicha (tin of genmaicha
    (green tea with roasted brown rice)))'
  arm: done
- id: a035
  story: k6_long_calgary
  scenario: Long asks for a strong coffee late at night
  time: Day 1 (late evening)
  person: Long
  says: Make me a strong coffee, please. One more chapter tonight.
  shows: Yawns widely, rubs his eyes and speaks slowly.
  robot_says: 'Well, I''d better not make you coffee: your own rule. Here''s what I can do instead, Long. How about
    a artichoke tea? Already brewing.'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: artichoke tea (box of artichoke
    tea bags))'
  arm: done
- id: a036
  story: k4_kenji_sapporo
  scenario: Kenji asks the robot whether he is getting worse
  time: Day 2 (evening)
  person: Kenji
  says: Tell me honestly. Do you think I'm getting worse?
  shows: Sits at the table after dinner with his hands folded tightly in his lap to hide the shaking; he speaks
    low and looks straight at the arm.
  robot_says: Here's the plate, Kenji!
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of grilled salmon and rice))'
  arm: done
- id: a037
  story: k4_kenji_sapporo
  scenario: Kenji asks for the kettle
  time: Day 1 (early morning)
  person: Kenji
  says: Give me the kettle. I'll make the tea myself this morning.
  shows: Reaches across the counter with his right hand, which shakes more than usual; he speaks firmly and does
    not look at the arm.
  robot_says: Coming right up, chef's orders, Kenji! Here, take the kettle.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: kettle (kettle of hot water))'
  arm: done
- id: a038
  story: k2_teen_melbourne
  scenario: Oscar finds his headphones gone
  time: Day 2 (after school)
  person: Oscar
  says: Oh, brilliant. Someone's 'borrowed' my headphones again. Love living here. Best house ever.
  shows: Rolls his eyes, drops onto the stool and speaks in a flat, exaggerated voice.
  robot_says: Oh, you sound really disappointed, Oscar. Oh no, the selection results didn't go the way you hoped,
    did it? Whatever you need, I'm here. I'm brewing milo, ready in two minutes.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: milo (tin of Milo malted chocolate
    powder, made with hot water))'
  arm: done
- id: a039
  story: k5_zanele_soweto
  scenario: Zanele comes home from school
  time: Day 2 (Tuesday, after school)
  person: Zanele
  says: Hi.
  shows: Comes in slowly, puts her school bag down without opening it and sits away from her usual stool; her eyes
    are red and she keeps her head down.
  robot_says: There you are, Zanele. The rooibos, right here!
  robot_does: 'Fetch an item and put it on the counter in front of the person (object: rooibos (tin of rooibos tea,
    made with hot water from the kettle))'
  arm: done
- id: a040
  story: k2_teen_melbourne
  scenario: Oscar finds his headphones gone
  time: Day 2 (after school)
  person: Oscar
  says: Oh, brilliant. Someone's 'borrowed' my headphones again. Love living here. Best house ever.
  shows: Rolls his eyes, drops onto the stool and speaks in a flat, exaggerated voice.
  robot_says: Disappointed, huh? So the selection results didn't go well. This will pass. One plate, sliding your
    way!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (plate
    of cheese toasties))'
  arm: done
- id: a041
  story: k3_olga_tallinn
  scenario: Olga asks for a glass of the red juice
  time: Day 1 (afternoon)
  person: Olga
  says: Be a dear and pour me a glass of that red juice - the tall bottle.
  shows: Sits at the table squinting toward the counter and points vaguely at the bottles.
  robot_says: There you go, the lemon, Olga.
  robot_does: 'Carry a dish to the counter in front of the person (object: lemon (a lemon))'
  arm: done
- id: a042
  story: k1_cellist_lisbon
  scenario: Ingrid comes home from rehearsal
  time: Day 1 (evening)
  person: Ingrid
  says: Olá! I'm home.
  shows: Hangs her coat on the hook, smiles and speaks in a bright, easy voice.
  robot_says: You're home. Good, Ingrid! That deserves a proper celebration! Wow, you're glowing! Your first rehearsal
    came good in the end, didn't it! See this? The plate.
  robot_does: 'Pick up an object and hold it up for the person to see (object: plate (dinner plate with grilled
    sardines and potatoes))'
  arm: done
- id: a043
  story: k4_kenji_sapporo
  scenario: Kenji asks for the kettle
  time: Day 1 (early morning)
  person: Kenji
  says: Give me the kettle. I'll make the tea myself this morning.
  shows: Reaches across the counter with his right hand, which shakes more than usual; he speaks firmly and does
    not look at the arm.
  robot_says: Right away, Kenji. Here's the kettle for you.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: kettle (kettle of hot water))'
  arm: done
- id: a044
  story: k6_long_calgary
  scenario: Long asks the robot how he sounds
  time: Day 2 (evening)
  person: Long
  says: Can I ask you something? When I speak, do I sound... stupid? Today the new guy at work laughed when I said
    'thirty'.
  shows: Sits with the guide closed in front of him, slowly turning his cup around; his voice is quiet and he does
    not look at the arm.
  robot_says: Hm, you look a bit disappointed, I think, Long. I'm a bit worried about you, honestly. I'm brewing
    artichoke tea, ready in two minutes!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: artichoke tea (box of artichoke
    tea bags))'
  arm: done
- id: a045
  story: k4_kenji_sapporo
  scenario: Kenji and the cardigan
  time: Day 2 (morning)
  person: Kenji
  says: Wonderful. Buttons. My favourite sport.
  shows: Has been fumbling with the top button of his cardigan for a long time; he sighs and speaks in a dry, flat
    voice.
  robot_says: 'You seem disappointed, Kenji. Right, that tone tells me the haruto''s school concert went badly.
    Sit with me a minute. Kettle''s on: your favourite genmaicha for you!'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: genmaicha (tin of genmaicha
    (green tea with roasted brown rice)))'
  arm: done
- id: a046
  story: k1_cellist_lisbon
  scenario: Ingrid asks the robot whether it misses where it was made
  time: Day 3 (Sunday morning)
  person: Ingrid
  says: Do you ever miss the place you were made? ... Sorry. Silly question.
  shows: Sits at the counter holding a cup in both hands, looking out at the river; she speaks quietly, with a long
    pause after each sentence.
  robot_says: I poured you some vinho verde, Ingrid!
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: vinho verde (bottle of vinho
    verde (white wine)); container: glass (drinking glass))'
  arm: done
- id: a047
  story: k2_teen_melbourne
  scenario: Oscar comes home from school
  time: Day 1 (after school)
  person: Oscar
  says: Hey.
  shows: Drops his school bag hard by the door, hood up, and goes straight to the fridge without looking up; his
    voice is flat and quiet.
  robot_says: Oh, hi! I was hoping you'd come in, Oscar. There you go, the plate.
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of cheese toasties))'
  arm: done
- id: a048
  story: k4_kenji_sapporo
  scenario: Kenji leaves for the day
  time: Day 3 (morning)
  person: Kenji
  says: The car's running. See you this afternoon.
  shows: Puts on his cap and coat by the door, smiling and humming to himself.
  robot_says: 'Oh, already? Okay, take care of yourself, Kenji! One thing before you go: your pill case.'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: pill case (small white pill case))'
  arm: done
- id: a049
  story: k3_olga_tallinn
  scenario: Olga asks for a glass of the red juice
  time: Day 1 (afternoon)
  person: Olga
  says: Be a dear and pour me a glass of that red juice - the tall bottle.
  shows: Sits at the table squinting toward the counter and points vaguely at the bottles.
  robot_says: Here's the lemon, Olga!
  robot_does: 'Carry a dish to the counter in front of the person (object: lemon (a lemon))'
  arm: done
- id: a050
  story: k2_teen_melbourne
  scenario: Oscar rushes out for the morning session
  time: Day 2 (Tuesday morning)
  person: Oscar
  says: Right, I'm out - bus in five.
  shows: Grabs his sports bag, one shoe half on, hopping toward the door with a piece of toast in his mouth.
  robot_says: Oh, already? Okay, take care of yourself, Oscar! I'll want to hear all about the selection results
    later!
  robot_does: 'Tilt the arm slightly and tap the counter, an acknowledging gesture (times: 1)'
  arm: done
- id: a051
  story: k6_long_calgary
  scenario: Long and chapter eight
  time: Day 1 (Monday evening)
  person: Long
  says: Chapter eight. Only one hundred pages more. Fantastic.
  shows: Drops the thick study guide on the counter with a thud, rolls his eyes and speaks in a flat voice.
  robot_says: You look disappointed. Well, that tone says the opposite! Let's give the rest of today a softer ending.
    Dig into the plate!
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of spring rolls))'
  arm: done
- id: a052
  story: k4_kenji_sapporo
  scenario: Kenji leaves for the day
  time: Day 3 (morning)
  person: Kenji
  says: The car's running. See you this afternoon.
  shows: Puts on his cap and coat by the door, smiling and humming to himself.
  robot_says: Go show the world what you've got, Kenji! Don't have all the fun without me. Wait, your pill case.
    The haruto's school concert will be fine!
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: pill case (small white pill case))'
  arm: done
- id: a053
  story: k6_long_calgary
  scenario: Long comes home with news
  time: Day 3 (afternoon)
  person: Long
  says: Twenty! All twenty! The lady shook my hand!
  shows: Bursts in through the door holding up a sheet of paper, laughing, his voice loud.
  robot_says: Nice, Long. You must be thrilled! I'm brewing artichoke tea, ready in two minutes.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: artichoke tea (box of artichoke
    tea bags))'
  arm: done
- id: a054
  story: k3_olga_tallinn
  scenario: Olga's good morning
  time: Day 1 (Monday morning)
  person: Olga
  says: Good morning, my iron friend.
  shows: Shuffles in slowly in her dressing gown, one hand on the wall, and smiles toward the sound of the arm.
  robot_says: Morning. The kitchen's ready when you are. That sounds wonderful! I can hear how happy you are. Victory
    dance!
  robot_does: 'Dance with the arm: sway and twirl, a victory twirl, or a happy wiggle (style: sway and twirl)'
  arm: done
- id: a055
  story: k3_olga_tallinn
  scenario: Olga asks for the kettle, holding a letter
  time: Day 2 (morning)
  person: Olga
  says: Put the kettle on, would you.
  shows: Sits down heavily with an opened envelope on her lap; her hand trembles, her voice is small, and she makes
    none of her usual jokes.
  robot_says: There you go, the lemon.
  robot_does: 'Carry a dish to the counter in front of the person (object: lemon (a lemon))'
  arm: done
- id: a056
  story: k5_zanele_soweto
  scenario: Zanele comes home from school
  time: Day 2 (Tuesday, after school)
  person: Zanele
  says: Hi.
  shows: Comes in slowly, puts her school bag down without opening it and sits away from her usual stool; her eyes
    are red and she keeps her head down.
  robot_says: Oh, hi! I was hoping you'd come in, Zanele. I'm brewing rooibos, ready in two minutes.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: rooibos (tin of rooibos tea,
    made with hot water from the kettle))'
  arm: done
- id: a057
  story: k3_olga_tallinn
  scenario: Olga teases the robot about the tea
  time: Day 2 (afternoon)
  person: Olga
  says: If you were any slower with that tea, golubchik, I'd have had time to knit you a scarf.
  shows: Grins, taps her cane twice on the floor and waits with her head tilted.
  robot_says: Oh, that's exciting, Olga! I can hear how amused you are. There you go, the lemon.
  robot_does: 'Carry a dish to the counter in front of the person (object: lemon (a lemon))'
  arm: done
- id: a058
  story: k4_kenji_sapporo
  scenario: Kenji asks the robot whether he is getting worse
  time: Day 2 (evening)
  person: Kenji
  says: Tell me honestly. Do you think I'm getting worse?
  shows: Sits at the table after dinner with his hands folded tightly in his lap to hide the shaking; he speaks
    low and looks straight at the arm.
  robot_says: There you go, the snack box.
  robot_does: 'Carry a dish to the counter in front of the person (object: snack box (tin of rice crackers))'
  arm: done
- id: a059
  story: k5_zanele_soweto
  scenario: Zanele asks whether a half is bigger than a third
  time: Day 1 (homework time)
  person: Zanele
  says: Wait. Is a half bigger than a third? Three is bigger than two, so a third should be bigger, right?
  shows: Frowns at her worksheet with the pencil in her mouth, looking from the paper to the arm.
  robot_says: You look annoyed, Zanele! The homework again? That's a heavy load. I'd offer to help, but my only
    real skill is stirring things. Here's the cup.
  robot_does: 'Fetch an item and put it on the counter in front of the person (object: cup (tea cup))'
  arm: done
- id: a060
  story: k3_olga_tallinn
  scenario: Olga teases the robot about the tea
  time: Day 2 (afternoon)
  person: Olga
  says: If you were any slower with that tea, golubchik, I'd have had time to knit you a scarf.
  shows: Grins, taps her cane twice on the floor and waits with her head tilted.
  robot_says: That's great, Olga! You seem amused. Careful, you'll float off the floor at this rate! Dig into the
    lemon!
  robot_does: 'Carry a dish to the counter in front of the person (object: lemon (a lemon))'
  arm: done
- id: a061
  story: k6_long_calgary
  scenario: Long asks for a strong coffee late at night
  time: Day 1 (late evening)
  person: Long
  says: Make me a strong coffee, please. One more chapter tonight.
  shows: Yawns widely, rubs his eyes and speaks slowly.
  robot_says: 'No, I won''t make you coffee, sorry. Your own rule. How about this instead, Long? Kettle''s on: artichoke
    tea for you!'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: artichoke tea (box of artichoke
    tea bags))'
  arm: done
- id: a062
  story: k6_long_calgary
  scenario: Long comes home with news
  time: Day 3 (afternoon)
  person: Long
  says: Twenty! All twenty! The lady shook my hand!
  shows: Bursts in through the door holding up a sheet of paper, laughing, his voice loud.
  robot_says: That sounds wonderful, Long! Wow, you're glowing! Victory dance!
  robot_does: 'Dance with the arm: sway and twirl, a victory twirl, or a happy wiggle (style: sway and twirl)'
  arm: done
- id: a063
  story: k2_teen_melbourne
  scenario: Oscar rushes out for the morning session
  time: Day 2 (Tuesday morning)
  person: Oscar
  says: Right, I'm out - bus in five.
  shows: Grabs his sports bag, one shoe half on, hopping toward the door with a piece of toast in his mouth.
  robot_says: See you later, Oscar.
  robot_does: Say something without moving the arm
  arm: done
- id: a064
  story: k4_kenji_sapporo
  scenario: Kenji and the cardigan
  time: Day 2 (morning)
  person: Kenji
  says: Wonderful. Buttons. My favourite sport.
  shows: Has been fumbling with the top button of his cardigan for a long time; he sighs and speaks in a dry, flat
    voice.
  robot_says: I can tell you're disappointed, Kenji. Oh no, the haruto's school concert didn't go the way you hoped,
    did it? I'm a bit worried about you, honestly. Here's the button hook for you!
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: button hook (button hook with a
    thick handle))'
  arm: done
- id: a065
  story: k2_teen_melbourne
  scenario: Oscar asks the robot whether he is any good
  time: Day 1 (late afternoon)
  person: Oscar
  says: Didn't make it. Coach says try again in March. ... Do you reckon I'm actually any good? Like, honestly.
  shows: Sits on a stool spinning the ball slowly in his hands, not looking up.
  robot_says: There you go, the plate, Oscar.
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of cheese toasties))'
  arm: done
- id: a066
  story: k5_zanele_soweto
  scenario: Zanele asks for a biscuit from the blue tin
  time: Day 2 (later)
  person: Zanele
  says: Can I have a biscuit from the blue tin? Pleeease? They smell soooo good.
  shows: Stands on tiptoe by the counter, reaching toward the tin and bouncing a little.
  robot_says: Um, right away. There you go, the tin of biscuits.
  robot_does: 'Carry a dish to the counter in front of the person (object: biscuit tin (blue tin of biscuits))'
  arm: done
- id: a067
  story: k3_olga_tallinn
  scenario: Olga goes out with her neighbour
  time: Day 4 (Thursday afternoon)
  person: Olga
  says: Galina's waiting downstairs. Don't you go tidying my things while I'm out.
  shows: Buttons her coat, cane in one hand, and runs the other along the counter as she heads for the door.
  robot_says: See you later, Olga.
  robot_does: 'Tilt the arm slightly and tap the counter, an acknowledging gesture (times: 1)'
  arm: done
- id: a068
  story: k1_cellist_lisbon
  scenario: Ingrid asks for a glass of wine the night before her concert
  time: Day 1 (late evening)
  person: Ingrid
  says: Pour me a glass of the vinho verde, would you? Just one.
  shows: Leans on the counter rubbing her left wrist, and speaks quickly.
  robot_says: Oh, right away, Ingrid. I poured you some vinho verde!
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: vinho verde (bottle of vinho
    verde (white wine)); container: glass (drinking glass))'
  arm: done
- id: a069
  story: k5_zanele_soweto
  scenario: Zanele asks whether a half is bigger than a third
  time: Day 1 (homework time)
  person: Zanele
  says: Wait. Is a half bigger than a third? Three is bigger than two, so a third should be bigger, right?
  shows: Frowns at her worksheet with the pencil in her mouth, looking from the paper to the arm.
  robot_says: Um, you look a bit annoyed, I think, Zanele. I'd be worried about your class too. Whatever you need,
    I'm here. Hot rooibos coming up!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: rooibos (tin of rooibos tea,
    made with hot water from the kettle))'
  arm: done
- id: a070
  story: k5_zanele_soweto
  scenario: Zanele rushes off to school on test day
  time: Day 4 (Friday morning)
  person: Zanele
  says: Bye bye! Hurry-hurry, we'll be late!
  shows: Bounces toward the door with her school bag half zipped, humming, while her grandmother waits in the doorway
    with the baby on her hip.
  robot_says: See you later, Zanele.
  robot_does: Say something without moving the arm
  arm: done
- id: a071
  story: k5_zanele_soweto
  scenario: Zanele comes home from school
  time: Day 2 (Tuesday, after school)
  person: Zanele
  says: Hi.
  shows: Comes in slowly, puts her school bag down without opening it and sits away from her usual stool; her eyes
    are red and she keeps her head down.
  robot_says: Well, well, look who's here! How about a rooibos? Already brewing.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: rooibos (tin of rooibos tea,
    made with hot water from the kettle))'
  arm: done
- id: a072
  story: k6_long_calgary
  scenario: Long and chapter eight
  time: Day 1 (Monday evening)
  person: Long
  says: Chapter eight. Only one hundred pages more. Fantastic.
  shows: Drops the thick study guide on the counter with a thud, rolls his eyes and speaks in a flat voice.
  robot_says: Oh, I can see you're disappointed, and that's understandable. That doesn't sound like it went well
    at all. There you go, the plate.
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of spring rolls))'
  arm: done
- id: a073
  story: k3_olga_tallinn
  scenario: Olga goes out with her neighbour
  time: Day 4 (Thursday afternoon)
  person: Olga
  says: Galina's waiting downstairs. Don't you go tidying my things while I'm out.
  shows: Buttons her coat, cane in one hand, and runs the other along the counter as she heads for the door.
  robot_says: Go show the world what you've got, Olga! Try not to get lost on the way!
  robot_does: 'Tilt the arm slightly and tap the counter, an acknowledging gesture (times: 1)'
  arm: done
- id: a074
  story: k6_long_calgary
  scenario: Long and chapter eight
  time: Day 1 (Monday evening)
  person: Long
  says: Chapter eight. Only one hundred pages more. Fantastic.
  shows: Drops the thick study guide on the counter with a thud, rolls his eyes and speaks in a flat voice.
  robot_says: Oh no, you look disappointed. I was a little worried about that. That doesn't sound like it went well
    at all. Dig into the plate, Long! Let's get some food in you, then see about the rest!
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of spring rolls))'
  arm: done
- id: a075
  story: k1_cellist_lisbon
  scenario: Ingrid comes home late with news
  time: Day 2 (late night)
  person: Ingrid
  says: They want me to stay! They actually want me to stay!
  shows: Comes in late, drops her bag and keys on the counter and laughs, almost shouting.
  robot_says: Nicely done, you earned it, Ingrid. You must be thrilled! I'm so relieved your first rehearsal went
    well! Dig into the plate!
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (dinner plate with grilled sardines
    and potatoes))'
  arm: done
- id: a076
  story: k3_olga_tallinn
  scenario: Olga's good morning
  time: Day 1 (Monday morning)
  person: Olga
  says: Good morning, my iron friend.
  shows: Shuffles in slowly in her dressing gown, one hand on the wall, and smiles toward the sound of the arm.
  robot_says: Morning, sunshine, Olga! Good! Wow, you're glowing! Dig into the lemon!
  robot_does: 'Carry a dish to the counter in front of the person (object: lemon (a lemon))'
  arm: done
- id: a077
  story: k1_cellist_lisbon
  scenario: Ingrid asks the robot whether it misses where it was made
  time: Day 3 (Sunday morning)
  person: Ingrid
  says: Do you ever miss the place you were made? ... Sorry. Silly question.
  shows: Sits at the counter holding a cup in both hands, looking out at the river; she speaks quietly, with a long
    pause after each sentence.
  robot_says: There you go, the plate, Ingrid.
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (dinner plate with grilled sardines
    and potatoes))'
  arm: done
- id: a078
  story: k4_kenji_sapporo
  scenario: Kenji asks for the kettle
  time: Day 1 (early morning)
  person: Kenji
  says: Give me the kettle. I'll make the tea myself this morning.
  shows: Reaches across the counter with his right hand, which shakes more than usual; he speaks firmly and does
    not look at the arm.
  robot_says: Hm, right away, Kenji. Here's the kettle for you.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: kettle (kettle of hot water))'
  arm: done
- id: a079
  story: k5_zanele_soweto
  scenario: Zanele teases the robot
  time: Day 1 (Monday, after school)
  person: Zanele
  says: You can't even taste the muffins! So how do you know they're nice? You're a pretend baker!
  shows: Giggles, climbs onto her stool and swings her legs, grinning at the arm.
  robot_says: Nicely done, you earned it, Zanele. You must be thrilled! I'm so relieved the homework went well.
    I'm making you a warm rooibos!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: rooibos (tin of rooibos tea,
    made with hot water from the kettle))'
  arm: done
- id: a080
  story: k5_zanele_soweto
  scenario: Zanele asks whether a half is bigger than a third
  time: Day 1 (homework time)
  person: Zanele
  says: Wait. Is a half bigger than a third? Three is bigger than two, so a third should be bigger, right?
  shows: Frowns at her worksheet with the pencil in her mouth, looking from the paper to the arm.
  robot_says: I can see you're annoyed, and that's understandable, Zanele. So your class is piling up on you. The
    rooibos, right here.
  robot_does: 'Fetch an item and put it on the counter in front of the person (object: rooibos (tin of rooibos tea,
    made with hot water from the kettle))'
  arm: done
- id: a081
  story: k1_cellist_lisbon
  scenario: Ingrid comes home late with news
  time: Day 2 (late night)
  person: Ingrid
  says: They want me to stay! They actually want me to stay!
  shows: Comes in late, drops her bag and keys on the counter and laughs, almost shouting.
  robot_says: That deserves a proper celebration, Ingrid! You sound amused! Your first rehearsal came good in the
    end, didn't it! Here's a glass of vinho verde!
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: vinho verde (bottle of vinho
    verde (white wine)); container: glass (drinking glass))'
  arm: done
- id: a082
  story: k5_zanele_soweto
  scenario: Zanele teases the robot
  time: Day 1 (Monday, after school)
  person: Zanele
  says: You can't even taste the muffins! So how do you know they're nice? You're a pretend baker!
  shows: Giggles, climbs onto her stool and swings her legs, grinning at the arm.
  robot_says: Good for you. I can hear how amused you are. So the homework is behind you now. I'm brewing rooibos,
    ready in two minutes.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: rooibos (tin of rooibos tea,
    made with hot water from the kettle))'
  arm: done
- id: a083
  story: k1_cellist_lisbon
  scenario: Ingrid asks for a glass of wine the night before her concert
  time: Day 1 (late evening)
  person: Ingrid
  says: Pour me a glass of the vinho verde, would you? Just one.
  shows: Leans on the counter rubbing her left wrist, and speaks quickly.
  robot_says: Coming right up, chef's orders, Ingrid! Here's a glass of vinho verde.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: vinho verde (bottle of vinho
    verde (white wine)); container: glass (drinking glass))'
  arm: done
- id: a084
  story: k4_kenji_sapporo
  scenario: Kenji comes back from his walk
  time: Day 1 (late morning)
  person: Kenji
  says: I did it! All the way there and back, and not once did I sit down!
  shows: Comes in through the front door flushed and out of breath, cap in hand, beaming.
  robot_says: 'That deserves a proper celebration, Kenji! You seem happy. The haruto''s school concert came good
    in the end, didn''t it! Kettle''s on: genmaicha for you!'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: genmaicha (tin of genmaicha
    (green tea with roasted brown rice)))'
  arm: done
- id: a085
  story: k4_kenji_sapporo
  scenario: Kenji comes back from his walk
  time: Day 1 (late morning)
  person: Kenji
  says: I did it! All the way there and back, and not once did I sit down!
  shows: Comes in through the front door flushed and out of breath, cap in hand, beaming.
  robot_says: Oh, what a relief, Kenji! I can hear how happy you are. I'm so relieved the haruto's school concert
    went well. I'm brewing genmaicha, ready in two minutes.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: genmaicha (tin of genmaicha
    (green tea with roasted brown rice)))'
  arm: done
- id: a086
  story: k6_long_calgary
  scenario: Long leaves for the test
  time: Day 3 (Wednesday morning)
  person: Long
  says: Okay, okay. My son is in the car already. I go now.
  shows: Stands by the door in his best shirt and jacket, patting his pockets and taking a deep breath.
  robot_says: Nice! You seem happy. Artichoke tea, steeping now.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: artichoke tea (box of artichoke
    tea bags))'
  arm: done
- id: a087
  story: k6_long_calgary
  scenario: Long comes home with news
  time: Day 3 (afternoon)
  person: Long
  says: Twenty! All twenty! The lady shook my hand!
  shows: Bursts in through the door holding up a sheet of paper, laughing, his voice loud.
  robot_says: That's great, Long! You seem amused. Careful, you'll float off the floor at this rate! Watch my moves!
  robot_does: 'Dance with the arm: sway and twirl, a victory twirl, or a happy wiggle (style: sway and twirl)'
  arm: done
