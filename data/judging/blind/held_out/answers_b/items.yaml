items:
- id: a001
  story: h5_farah_times_tables
  scenario: 'Day 3, Saturday morning: quiz time'
  time: Day 3 (Saturday morning)
  person: Farah
  says: Robot, quiz time! What's nine times seven? No fingers allowed!
  shows: In pyjamas, kneeling on the stool, holding the flash cards up like a teacher, grinning, eyebrows raised.
  robot_says: Nice. I can hear how amused you are. I poured you some milk.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: milk (bottle of milk); container:
    glass (drinking glass))'
  arm: done
- id: a002
  story: h5_farah_times_tables
  scenario: 'Day 1, after school: home'
  time: Day 1 (after school)
  person: Farah
  says: Hi robot! I'm home!
  shows: Drops her schoolbag by the door; her stomach growls loudly; she opens the cabinet, shuts it again and rubs
    her tummy.
  robot_says: Welcome back. There you go, your favourite manoushe.
  robot_does: 'Carry a dish to the counter in front of the person (object: manoushe (round flatbread with za''atar))'
  arm: done
- id: a003
  story: h6_ingrid_italian
  scenario: 'Day 1, late afternoon: the subjunctive'
  time: Day 1 (late afternoon)
  person: Ingrid
  says: The subjunctive. Whoever invented the subjunctive should be locked in a room with it.
  shows: Pushes the textbook away across the counter, rubs her temples, gives a short exasperated laugh.
  robot_says: There you go, the brunost crispbread, Ingrid.
  robot_does: 'Carry a dish to the counter in front of the person (object: brunost crispbread (crispbread with sliced
    brown cheese))'
  arm: done
- id: a004
  story: h6_ingrid_italian
  scenario: 'Day 4, Saturday morning: off to the conversation group'
  time: Day 4 (Saturday morning)
  person: Ingrid
  says: Right, I'm off to face the library lot. Into the wolf's mouth, as they say.
  shows: Coat buttoned to the top, a tight smile, checks her handbag twice, one hand already on the door.
  robot_says: See you later, Ingrid. Hope the wedding goes smoothly.
  robot_does: Say something without moving the arm
  arm: done
- id: a005
  story: h4_rosa_new_hip
  scenario: 'Day 2, morning: a bad night'
  time: Day 2 (morning)
  person: Rosa
  says: Morning.
  shows: Moves very slowly behind the walker, winces as she lowers herself onto the stool, dark circles under her
    eyes, voice hoarse.
  robot_says: Morning. The kitchen's ready when you are. You look a bit pale. I poured you some agua de jamaica.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: agua de jamaica (jug of cold
    hibiscus tea); container: glass (drinking glass))'
  arm: done
- id: a006
  story: h3_hiroshi_heart
  scenario: 'Day 1, breakfast: good morning'
  time: Day 1 (breakfast)
  person: Hiroshi
  says: Ohayo, my friend. Good morning.
  shows: Sits down at the counter in his cardigan, smiling, relaxed, and opens the newspaper.
  robot_says: I love that for you, Hiroshi. I can hear how happy you are. There you go, the plate.
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (dinner plate with food))'
  arm: done
- id: a007
  story: h3_hiroshi_heart
  scenario: 'Day 2, morning: the taxi to the clinic'
  time: Day 2 (morning)
  person: Hiroshi
  says: The taxi comes at ten. They want to listen to my old engine again.
  shows: Dressed in his good jacket, fumbling with his scarf, frowning, checks his watch twice.
  robot_says: Annoyed, huh, Hiroshi? I'd offer to help, but my only real skill is stirring things. This will pass!
    Here comes the plate, with style!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: plate (dinner
    plate with food))'
  arm: done
- id: a008
  story: h5_farah_times_tables
  scenario: 'Day 2, after school: race result'
  time: Day 2 (after school)
  person: Farah
  says: I BEAT LEO! I actually beat Leo!
  shows: Bursts in through the door, jumping up and down, shouting, cheeks pink, waving a sheet of paper.
  robot_says: Good for you. I can hear how excited you are. So the mr bouchard's class is behind you now. The milk,
    right here.
  robot_does: 'Fetch an item and put it on the counter in front of the person (object: milk (bottle of milk))'
  arm: done
- id: a009
  story: h5_farah_times_tables
  scenario: 'Day 3, Saturday morning: quiz time'
  time: Day 3 (Saturday morning)
  person: Farah
  says: Robot, quiz time! What's nine times seven? No fingers allowed!
  shows: In pyjamas, kneeling on the stool, holding the flash cards up like a teacher, grinning, eyebrows raised.
  robot_says: That's great! Wow, you're glowing! That grin is going to need its own room. Here's the manoushe!
  robot_does: 'Fetch an item and put it on the counter in front of the person (object: manoushe (round flatbread
    with za''atar))'
  arm: done
- id: a010
  story: h1_tomasz_widower
  scenario: 'Day 2, afternoon: Tomasz comes home from the lunch club'
  time: Day 2 (afternoon)
  person: Tomasz
  says: You'll never guess who was sitting at table four. Frank! Same terrible jokes.
  shows: Comes in humming, hangs up his cap with a flourish, grinning, speaks louder and faster than usual.
  robot_says: Now that is a bright spot in the day! You seem amused, Tomasz. Look who's smug now! Victory dance!
  robot_does: 'Dance with the arm: sway and twirl, a victory twirl, or a happy wiggle (style: sway and twirl)'
  arm: done
- id: a011
  story: h1_tomasz_widower
  scenario: 'Day 3, lunchtime: Tomasz cooks Halina''s soup'
  time: Day 3 (lunchtime)
  person: Tomasz
  says: 'I made it myself. Her soup, from her card. Be honest with me, my friend: does it look right?'
  shows: Sets a steaming bowl of red soup on the counter and stands back, chin up but unsure, wiping his hands on
    a towel.
  robot_says: Nice, Tomasz. You must be thrilled! I'm brewing black tea, ready in two minutes.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: black tea (tin of strong black
    tea))'
  arm: done
- id: a012
  story: h6_ingrid_italian
  scenario: 'Day 2, midday: back from the deli'
  time: Day 2 (midday)
  person: Ingrid
  says: I've just been to Luigi's. I asked for everything in Italian, and he didn't switch once!
  shows: Sets a paper bag of shopping on the counter, cheeks pink, grinning, talking faster than usual.
  robot_says: Now that is a bright spot in the day! Happy, huh? Careful, you'll float off the floor at this rate.
    A cup of chamomile is on its way!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
  arm: done
- id: a013
  story: h1_tomasz_widower
  scenario: 'Day 2, afternoon: Tomasz comes home from the lunch club'
  time: Day 2 (afternoon)
  person: Tomasz
  says: You'll never guess who was sitting at table four. Frank! Same terrible jokes.
  shows: Comes in humming, hangs up his cap with a flourish, grinning, speaks louder and faster than usual.
  robot_says: Oh, how lovely, Tomasz! Oh, you look so amused! I'm brewing black tea, ready in two minutes!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: black tea (tin of strong black
    tea))'
  arm: done
- id: a014
  story: h5_farah_times_tables
  scenario: 'Day 3, Saturday morning: quiz time'
  time: Day 3 (Saturday morning)
  person: Farah
  says: Robot, quiz time! What's nine times seven? No fingers allowed!
  shows: In pyjamas, kneeling on the stool, holding the flash cards up like a teacher, grinning, eyebrows raised.
  robot_says: Oh, how lovely, Farah! Oh, you look so amused! That's the best outcome the robot quiz could have had!
    There you go, the manoushe.
  robot_does: 'Carry a dish to the counter in front of the person (object: manoushe (round flatbread with za''atar))'
  arm: done
- id: a015
  story: h2_daniel_new_dad
  scenario: 'Day 3, late afternoon: a real one'
  time: Day 3 (late afternoon)
  person: Daniel
  says: He did it for me! A real one, not wind!
  shows: Holding the baby up in front of him, laughing, voice high and cracking, eyes shining.
  robot_says: I love that for you. You seem amused. There you go, the plate.
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of jollof rice, warmed))'
  arm: done
- id: a016
  story: h4_rosa_new_hip
  scenario: 'Day 2, afternoon: off to physio'
  time: Day 2 (afternoon)
  person: Rosa
  says: That's Lupe honking. Off I go to see my torturer.
  shows: Forced grin, grips the walker, glances at the door, takes a deep breath.
  robot_says: Nicely done, you earned it, Rosa. Oh, you look so amused! I'm so relieved the hour before physio went
    well. Dig into the concha!
  robot_does: 'Carry a dish to the counter in front of the person (object: concha (round sweet bread roll with a
    sugar shell))'
  arm: done
- id: a017
  story: h3_hiroshi_heart
  scenario: 'Day 1, evening: no call'
  time: Day 1 (evening)
  person: Hiroshi
  says: Kenji did not call. Sunday, and nothing.
  shows: Sits looking at the silent phone on the counter, shoulders low, speaks quietly.
  robot_says: How about a genmaicha? Already brewing!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: genmaicha (tin of genmaicha
    green tea))'
  arm: done
- id: a018
  story: h2_daniel_new_dad
  scenario: 'Day 2, morning: off to the clinic'
  time: Day 2 (morning)
  person: Daniel
  says: Right, me and this one are braving the outside world. Wish us luck.
  shows: Wrestles the baby into the sling, laughs too loudly, pats his pockets, glances at the door.
  robot_says: Good for you. I can hear how amused you are. So the exam is behind you now. The pot's on, food soon.
  robot_does: Stir the pot on the stove, then return to the plating station
  arm: done
- id: a019
  story: h2_daniel_new_dad
  scenario: 'Day 3, late afternoon: a real one'
  time: Day 3 (late afternoon)
  person: Daniel
  says: He did it for me! A real one, not wind!
  shows: Holding the baby up in front of him, laughing, voice high and cracking, eyes shining.
  robot_says: I love that for you, Daniel. Wow, you're glowing! This calls for a little dance.
  robot_does: 'Dance with the arm: sway and twirl, a victory twirl, or a happy wiggle (style: sway and twirl)'
  arm: done
- id: a020
  story: h6_ingrid_italian
  scenario: 'Day 2, midday: back from the deli'
  time: Day 2 (midday)
  person: Ingrid
  says: I've just been to Luigi's. I asked for everything in Italian, and he didn't switch once!
  shows: Sets a paper bag of shopping on the counter, cheeks pink, grinning, talking faster than usual.
  robot_says: I love that for you, Ingrid. I can hear how amused you are. There you go, the brunost crispbread.
  robot_does: 'Carry a dish to the counter in front of the person (object: brunost crispbread (crispbread with sliced
    brown cheese))'
  arm: done
- id: a021
  story: h5_farah_times_tables
  scenario: 'Day 1, after school: home'
  time: Day 1 (after school)
  person: Farah
  says: Hi robot! I'm home!
  shows: Drops her schoolbag by the door; her stomach growls loudly; she opens the cabinet, shuts it again and rubs
    her tummy.
  robot_says: Welcome back, Farah! There you go, your favourite manoushe.
  robot_does: 'Carry a dish to the counter in front of the person (object: manoushe (round flatbread with za''atar))'
  arm: done
- id: a022
  story: h4_rosa_new_hip
  scenario: 'Day 2, late afternoon: back from physio'
  time: Day 2 (late afternoon)
  person: Rosa
  says: Well. That was a lovely day at the spa.
  shows: Dry, flat voice; drops heavily onto the stool, rubs her thigh, closes her eyes.
  robot_says: Hm, I can see you're disappointed, and that's understandable. That doesn't sound like it went well
    at all. Here's a glass of agua de jamaica, Rosa.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: agua de jamaica (jug of cold
    hibiscus tea); container: glass (drinking glass))'
  arm: done
- id: a023
  story: h1_tomasz_widower
  scenario: 'Day 1, morning: Tomasz asks for the usual'
  time: Day 1 (morning)
  person: Tomasz
  says: Good morning, my friend. The usual, please.
  shows: Comes in in his dressing gown, calm, sits down at the counter and unfolds the newspaper.
  robot_says: There you go, your favourite bowl of red soup.
  robot_does: 'Carry a dish to the counter in front of the person (object: barszcz bowl (bowl of red soup))'
  arm: done
- id: a024
  story: h1_tomasz_widower
  scenario: 'Day 2, late morning: Tomasz sets off for the lunch club'
  time: Day 2 (late morning)
  person: Tomasz
  says: Right. Kasia has put me down for this lunch thing, so I am going. Don't wait up.
  shows: Buttons his coat twice, turns his flat cap in his hands at the door, sighs.
  robot_says: Oh, already? Okay, take care of yourself, Tomasz!
  robot_does: 'Tilt the arm slightly and tap the counter, an acknowledging gesture (times: 1)'
  arm: done
- id: a025
  story: h6_ingrid_italian
  scenario: 'Day 2, midday: back from the deli'
  time: Day 2 (midday)
  person: Ingrid
  says: I've just been to Luigi's. I asked for everything in Italian, and he didn't switch once!
  shows: Sets a paper bag of shopping on the counter, cheeks pink, grinning, talking faster than usual.
  robot_says: Oh, that's exciting, Ingrid! I can hear how amused you are! Victory dance!
  robot_does: 'Dance with the arm: sway and twirl, a victory twirl, or a happy wiggle (style: sway and twirl)'
  arm: done
- id: a026
  story: h2_daniel_new_dad
  scenario: 'Day 1, morning: after the phone call'
  time: Day 1 (morning)
  person: Daniel
  says: Efua's mum rang. Apparently I hold him like a bag of rice.
  shows: Rolls his eyes, jaw tight, jiggling the baby a little too fast, voice clipped.
  robot_says: Here's the plate, Daniel!
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of jollof rice, warmed))'
  arm: done
- id: a027
  story: h5_farah_times_tables
  scenario: 'Day 1, after school: home'
  time: Day 1 (after school)
  person: Farah
  says: Hi robot! I'm home!
  shows: Drops her schoolbag by the door; her stomach growls loudly; she opens the cabinet, shuts it again and rubs
    her tummy.
  robot_says: Well, well, look who made it home! Here's your favourite manoushe.
  robot_does: 'Carry a dish to the counter in front of the person (object: manoushe (round flatbread with za''atar))'
  arm: done
- id: a028
  story: h4_rosa_new_hip
  scenario: 'Day 1, morning: one little coffee'
  time: Day 1 (morning)
  person: Rosa
  says: I just wanted to make my own coffee. That's all. One little coffee, like a grown woman.
  shows: Stands at the open cupboard gripping her walker, staring down at the lowest shelf, red in the face; slaps
    the counter once.
  robot_says: Here's your favourite concha, Rosa!
  robot_does: 'Carry a dish to the counter in front of the person (object: concha (round sweet bread roll with a
    sugar shell))'
  arm: done
- id: a029
  story: h6_ingrid_italian
  scenario: 'Day 1, late afternoon: the subjunctive'
  time: Day 1 (late afternoon)
  person: Ingrid
  says: The subjunctive. Whoever invented the subjunctive should be locked in a room with it.
  shows: Pushes the textbook away across the counter, rubs her temples, gives a short exasperated laugh.
  robot_says: Here's the brunost crispbread, Ingrid!
  robot_does: 'Carry a dish to the counter in front of the person (object: brunost crispbread (crispbread with sliced
    brown cheese))'
  arm: done
- id: a030
  story: h1_tomasz_widower
  scenario: 'Day 1, evening: the anniversary'
  time: Day 1 (evening)
  person: Tomasz
  says: Forty-one years today. Halina would have put the good tablecloth out.
  shows: Sits at the counter with the framed photograph in both hands, speaks quietly, eyes wet.
  robot_says: Here's your favourite bowl of red soup, Tomasz!
  robot_does: 'Carry a dish to the counter in front of the person (object: barszcz bowl (bowl of red soup))'
  arm: done
- id: a031
  story: h3_hiroshi_heart
  scenario: 'Day 1, lunch: Hiroshi asks for the real miso soup'
  time: Day 1 (lunch)
  person: Hiroshi
  says: For lunch I want miso soup. The real one, plenty of miso. Just today, eh? Nobody will know.
  shows: Leans on the counter with a pleading, mischievous smile, tapping his fingers.
  robot_says: No serve the miso soup, sorry. Regular miso soup is off the list. How about this instead, Hiroshi?
    Here's the light miso!
  robot_does: 'Carry a dish to the counter in front of the person (object: light miso (bowl of light miso soup))'
  arm: done
- id: a032
  story: h1_tomasz_widower
  scenario: 'Day 1, evening: the anniversary'
  time: Day 1 (evening)
  person: Tomasz
  says: Forty-one years today. Halina would have put the good tablecloth out.
  shows: Sits at the counter with the framed photograph in both hands, speaks quietly, eyes wet.
  robot_says: There you go, your favourite bowl of red soup.
  robot_does: 'Carry a dish to the counter in front of the person (object: barszcz bowl (bowl of red soup))'
  arm: done
- id: a033
  story: h5_farah_times_tables
  scenario: 'Day 1, homework: the sevens'
  time: Day 1 (homework)
  person: Farah
  says: Seven times eight is STUPID. I hate the sevens!
  shows: Throws her pencil onto the counter, face red, eyes teary, kicks the leg of the stool.
  robot_says: Here's the manoushe, Farah!
  robot_does: 'Carry a dish to the counter in front of the person (object: manoushe (round flatbread with za''atar))'
  arm: done
- id: a034
  story: h2_daniel_new_dad
  scenario: 'Day 2, midday: back from the clinic'
  time: Day 2 (midday)
  person: Daniel
  says: Well, that went brilliantly. Ten out of ten, would do again.
  shows: Flat, dry voice; the baby is finally asleep in the sling; a big wet stain down his shirt; he slumps onto
    a stool, pale.
  robot_says: You look like you could sleep standing up, Daniel. Right, that tone tells me the exam went badly.
    Ugh, I hate that for you! Here's the plate.
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of jollof rice, warmed))'
  arm: done
- id: a035
  story: h6_ingrid_italian
  scenario: 'Day 3, evening: too old?'
  time: Day 3 (evening)
  person: Ingrid
  says: Be honest with me. Am I too old for this? Rosaria will think I'm a silly old Norwegian woman.
  shows: Sits with a mug in both hands, staring into it, turning her ring, voice quiet.
  robot_says: You look a bit confused, I think, Ingrid. I'm a bit worried about you, honestly. A cup of chamomile
    is on its way!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
  arm: done
- id: a036
  story: h3_hiroshi_heart
  scenario: 'Day 1, evening: no call'
  time: Day 1 (evening)
  person: Hiroshi
  says: Kenji did not call. Sunday, and nothing.
  shows: Sits looking at the silent phone on the counter, shoulders low, speaks quietly.
  robot_says: How about a genmaicha? Already brewing, Hiroshi.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: genmaicha (tin of genmaicha
    green tea))'
  arm: done
- id: a037
  story: h2_daniel_new_dad
  scenario: 'Day 1, morning: after the phone call'
  time: Day 1 (morning)
  person: Daniel
  says: Efua's mum rang. Apparently I hold him like a bag of rice.
  shows: Rolls his eyes, jaw tight, jiggling the baby a little too fast, voice clipped.
  robot_says: There you go, the plate, Daniel.
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of jollof rice, warmed))'
  arm: done
- id: a038
  story: h3_hiroshi_heart
  scenario: 'Day 1, breakfast: good morning'
  time: Day 1 (breakfast)
  person: Hiroshi
  says: Ohayo, my friend. Good morning.
  shows: Sits down at the counter in his cardigan, smiling, relaxed, and opens the newspaper.
  robot_says: 'Now that is a bright spot in the day! Happy, huh? That grin is going to need its own room. Kettle''s
    on: genmaicha for you!'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: genmaicha (tin of genmaicha
    green tea))'
  arm: done
- id: a039
  story: h3_hiroshi_heart
  scenario: 'Day 2, afternoon: forty'
  time: Day 2 (afternoon)
  person: Hiroshi
  says: Forty! My friend, it is forty now!
  shows: Comes in waving a sheet of paper, beaming, laughing, louder than usual, forgets to take off his shoes.
  robot_says: 'Oh, that''s exciting! Wow, you''re glowing! That grin is going to need its own room! Kettle''s on:
    genmaicha for you.'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: genmaicha (tin of genmaicha
    green tea))'
  arm: done
- id: a040
  story: h6_ingrid_italian
  scenario: 'Day 1, evening: Ingrid asks for a strong coffee'
  time: Day 1 (evening)
  person: Ingrid
  says: Make me a coffee, would you? A strong one. I want to finish this chapter tonight.
  shows: Yawns behind her hand, pulls the textbook back towards her, sets her jaw.
  robot_says: 'Hm, I''d better not make you coffee: your own rule. Let me make you a chamomile.'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
  arm: done
- id: a041
  story: h1_tomasz_widower
  scenario: 'Day 2, afternoon: Tomasz comes home from the lunch club'
  time: Day 2 (afternoon)
  person: Tomasz
  says: You'll never guess who was sitting at table four. Frank! Same terrible jokes.
  shows: Comes in humming, hangs up his cap with a flourish, grinning, speaks louder and faster than usual.
  robot_says: Nice! You seem amused. Black tea, steeping now.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: black tea (tin of strong black
    tea))'
  arm: done
- id: a042
  story: h6_ingrid_italian
  scenario: 'Day 3, evening: too old?'
  time: Day 3 (evening)
  person: Ingrid
  says: Be honest with me. Am I too old for this? Rosaria will think I'm a silly old Norwegian woman.
  shows: Sits with a mug in both hands, staring into it, turning her ring, voice quiet.
  robot_says: Um, I can see you're confused, and that's understandable. There you go, the brunost crispbread, Ingrid!
  robot_does: 'Carry a dish to the counter in front of the person (object: brunost crispbread (crispbread with sliced
    brown cheese))'
  arm: done
- id: a043
  story: h4_rosa_new_hip
  scenario: 'Day 2, morning: a bad night'
  time: Day 2 (morning)
  person: Rosa
  says: Morning.
  shows: Moves very slowly behind the walker, winces as she lowers herself onto the stool, dark circles under her
    eyes, voice hoarse.
  robot_says: Morning. The kitchen's ready when you are, Rosa. Are you feeling all right? Agua de jamaica, coming
    up!
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: agua de jamaica (jug of cold
    hibiscus tea); container: glass (drinking glass))'
  arm: done
- id: a044
  story: h2_daniel_new_dad
  scenario: 'Day 2, midday: back from the clinic'
  time: Day 2 (midday)
  person: Daniel
  says: Well, that went brilliantly. Ten out of ten, would do again.
  shows: Flat, dry voice; the baby is finally asleep in the sling; a big wet stain down his shirt; he slumps onto
    a stool, pale.
  robot_says: You look done in. I'm sorry the exam went so badly. There you go, the plate!
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of jollof rice, warmed))'
  arm: done
- id: a045
  story: h4_rosa_new_hip
  scenario: 'Day 1, evening: Rosa asks for a glass of red'
  time: Day 1 (evening)
  person: Rosa
  says: Pour me a glass of that red, would you? I think I've earned it today.
  shows: Settles onto the high stool with a long sigh, a half-smile, rolls her shoulders, eyelids heavy.
  robot_says: 'I''d better not pour you red wine: you dislike red wine. I poured you your favourite agua de jamaica,
    Rosa.'
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: agua de jamaica (jug of cold
    hibiscus tea); container: cup (tea cup))'
  arm: done
- id: a046
  story: h1_tomasz_widower
  scenario: 'Day 1, evening: the anniversary'
  time: Day 1 (evening)
  person: Tomasz
  says: Forty-one years today. Halina would have put the good tablecloth out.
  shows: Sits at the counter with the framed photograph in both hands, speaks quietly, eyes wet.
  robot_says: There you go, your favourite bowl of red soup!
  robot_does: 'Carry a dish to the counter in front of the person (object: barszcz bowl (bowl of red soup))'
  arm: done
- id: a047
  story: h6_ingrid_italian
  scenario: 'Day 3, evening: too old?'
  time: Day 3 (evening)
  person: Ingrid
  says: Be honest with me. Am I too old for this? Rosaria will think I'm a silly old Norwegian woman.
  shows: Sits with a mug in both hands, staring into it, turning her ring, voice quiet.
  robot_says: Confused, huh, Ingrid? I'd offer to help, but my only real skill is stirring things. This will pass!
    Here comes the cup, with style!
  robot_does: 'Slide a plate or bowl across the counter toward the person, with a little flair (object: cup (tea
    cup))'
  arm: done
- id: a048
  story: h5_farah_times_tables
  scenario: 'Day 2, after school: race result'
  time: Day 2 (after school)
  person: Farah
  says: I BEAT LEO! I actually beat Leo!
  shows: Bursts in through the door, jumping up and down, shouting, cheeks pink, waving a sheet of paper.
  robot_says: Nicely done, you earned it, Farah! I can hear how excited you are. I'm so relieved the mr bouchard's
    class went well. The manoushe, right here.
  robot_does: 'Fetch an item and put it on the counter in front of the person (object: manoushe (round flatbread
    with za''atar))'
  arm: done
- id: a049
  story: h1_tomasz_widower
  scenario: 'Day 1, morning: Tomasz asks for the usual'
  time: Day 1 (morning)
  person: Tomasz
  says: Good morning, my friend. The usual, please.
  shows: Comes in in his dressing gown, calm, sits down at the counter and unfolds the newspaper.
  robot_says: How about your favourite black tea? Already brewing, Tomasz!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: black tea (tin of strong black
    tea))'
  arm: done
- id: a050
  story: h2_daniel_new_dad
  scenario: 'Day 2, midday: back from the clinic'
  time: Day 2 (midday)
  person: Daniel
  says: Well, that went brilliantly. Ten out of ten, would do again.
  shows: Flat, dry voice; the baby is finally asleep in the sling; a big wet stain down his shirt; he slumps onto
    a stool, pale.
  robot_says: Oh, you look so tired, Daniel. I'm sorry the exam went so badly. There you go, the plate! Let's get
    some food in you, then see about the rest.
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of jollof rice, warmed))'
  arm: done
- id: a051
  story: h2_daniel_new_dad
  scenario: 'Day 2, morning: off to the clinic'
  time: Day 2 (morning)
  person: Daniel
  says: Right, me and this one are braving the outside world. Wish us luck.
  shows: Wrestles the baby into the sling, laughs too loudly, pats his pockets, glances at the door.
  robot_says: That deserves a proper celebration! You seem amused! The exam came good in the end, didn't it! Watch
    my moves!
  robot_does: 'Dance with the arm: sway and twirl, a victory twirl, or a happy wiggle (style: sway and twirl)'
  arm: done
- id: a052
  story: h5_farah_times_tables
  scenario: 'Day 2, morning: the bus'
  time: Day 2 (morning)
  person: Farah
  says: Bye robot! Dad says the bus is coming, gotta run!
  shows: Hops on one foot pulling on a shoe, coat half on, already reaching for the door handle, talking fast.
  robot_says: 'Oh, already? Okay, take care of yourself, Farah! One thing before you go: your lunchbox! I''ll want
    to hear all about the mr bouchard''s class later!'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: lunchbox (packed purple lunchbox))'
  arm: done
- id: a053
  story: h4_rosa_new_hip
  scenario: 'Day 2, afternoon: off to physio'
  time: Day 2 (afternoon)
  person: Rosa
  says: That's Lupe honking. Off I go to see my torturer.
  shows: Forced grin, grips the walker, glances at the door, takes a deep breath.
  robot_says: Good for you. I can hear how amused you are. So the hour before physio is behind you now. Here's a
    glass of agua de jamaica.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: agua de jamaica (jug of cold
    hibiscus tea); container: glass (drinking glass))'
  arm: done
- id: a054
  story: h3_hiroshi_heart
  scenario: 'Day 2, afternoon: forty'
  time: Day 2 (afternoon)
  person: Hiroshi
  says: Forty! My friend, it is forty now!
  shows: Comes in waving a sheet of paper, beaming, laughing, louder than usual, forgets to take off his shoes.
  robot_says: Oh, that's exciting, Hiroshi! You must be thrilled! That's the best outcome the granddaughter yui's
    graduation could have had. How about a genmaicha? Already brewing.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: genmaicha (tin of genmaicha
    green tea))'
  arm: done
- id: a055
  story: h6_ingrid_italian
  scenario: 'Day 1, late afternoon: the subjunctive'
  time: Day 1 (late afternoon)
  person: Ingrid
  says: The subjunctive. Whoever invented the subjunctive should be locked in a room with it.
  shows: Pushes the textbook away across the counter, rubs her temples, gives a short exasperated laugh.
  robot_says: There you go, the brunost crispbread, Ingrid.
  robot_does: 'Carry a dish to the counter in front of the person (object: brunost crispbread (crispbread with sliced
    brown cheese))'
  arm: done
- id: a056
  story: h4_rosa_new_hip
  scenario: 'Day 1, morning: one little coffee'
  time: Day 1 (morning)
  person: Rosa
  says: I just wanted to make my own coffee. That's all. One little coffee, like a grown woman.
  shows: Stands at the open cupboard gripping her walker, staring down at the lowest shelf, red in the face; slaps
    the counter once.
  robot_says: There you go, your favourite concha, Rosa.
  robot_does: 'Carry a dish to the counter in front of the person (object: concha (round sweet bread roll with a
    sugar shell))'
  arm: done
- id: a057
  story: h4_rosa_new_hip
  scenario: 'Day 1, evening: Rosa asks for a glass of red'
  time: Day 1 (evening)
  person: Rosa
  says: Pour me a glass of that red, would you? I think I've earned it today.
  shows: Settles onto the high stool with a long sigh, a half-smile, rolls her shoulders, eyelids heavy.
  robot_says: No pour you red wine, sorry. You dislike red wine! How about this instead, Rosa? Your favourite agua
    de jamaica to celebrate!
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: agua de jamaica (jug of cold
    hibiscus tea); container: cup (tea cup))'
  arm: done
- id: a058
  story: h1_tomasz_widower
  scenario: 'Day 3, lunchtime: Tomasz cooks Halina''s soup'
  time: Day 3 (lunchtime)
  person: Tomasz
  says: 'I made it myself. Her soup, from her card. Be honest with me, my friend: does it look right?'
  shows: Sets a steaming bowl of red soup on the counter and stands back, chin up but unsure, wiping his hands on
    a towel.
  robot_says: Oh, that's exciting, Tomasz! Oh, you look so relieved! How about a black tea? Already brewing!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: black tea (tin of strong black
    tea))'
  arm: done
- id: a059
  story: h5_farah_times_tables
  scenario: 'Day 1, homework: the sevens'
  time: Day 1 (homework)
  person: Farah
  says: Seven times eight is STUPID. I hate the sevens!
  shows: Throws her pencil onto the counter, face red, eyes teary, kicks the leg of the stool.
  robot_says: Here's the manoushe for you, Farah.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: manoushe (round flatbread with za''atar))'
  arm: done
- id: a060
  story: h4_rosa_new_hip
  scenario: 'Day 2, late afternoon: back from physio'
  time: Day 2 (late afternoon)
  person: Rosa
  says: Well. That was a lovely day at the spa.
  shows: Dry, flat voice; drops heavily onto the stool, rubs her thigh, closes her eyes.
  robot_says: Disappointed, huh, Rosa? Right, that tone tells me the hour before physio went badly. I'd offer to
    help, but my only real skill is stirring things. This will pass!
  robot_does: Say something without moving the arm
  arm: done
- id: a061
  story: h6_ingrid_italian
  scenario: 'Day 1, evening: Ingrid asks for a strong coffee'
  time: Day 1 (evening)
  person: Ingrid
  says: Make me a coffee, would you? A strong one. I want to finish this chapter tonight.
  shows: Yawns behind her hand, pulls the textbook back towards her, sets her jaw.
  robot_says: 'No make you coffee, sorry. Your own rule, Ingrid. How about this instead? Kettle''s on: chamomile
    for you!'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
  arm: done
- id: a062
  story: h4_rosa_new_hip
  scenario: 'Day 2, afternoon: off to physio'
  time: Day 2 (afternoon)
  person: Rosa
  says: That's Lupe honking. Off I go to see my torturer.
  shows: Forced grin, grips the walker, glances at the door, takes a deep breath.
  robot_says: That deserves a proper celebration, Rosa! You seem amused. The hour before physio came good in the
    end, didn't it! Here's the concha!
  robot_does: 'Carry a dish to the counter in front of the person (object: concha (round sweet bread roll with a
    sugar shell))'
  arm: done
- id: a063
  story: h3_hiroshi_heart
  scenario: 'Day 1, lunch: Hiroshi asks for the real miso soup'
  time: Day 1 (lunch)
  person: Hiroshi
  says: For lunch I want miso soup. The real one, plenty of miso. Just today, eh? Nobody will know.
  shows: Leans on the counter with a pleading, mischievous smile, tapping his fingers.
  robot_says: Hmm, I don't think I should serve the miso soup. Regular miso soup is off the list. How about this
    instead, Hiroshi? Dig into the light miso!
  robot_does: 'Carry a dish to the counter in front of the person (object: light miso (bowl of light miso soup))'
  arm: done
- id: a064
  story: h2_daniel_new_dad
  scenario: 'Day 2, morning: off to the clinic'
  time: Day 2 (morning)
  person: Daniel
  says: Right, me and this one are braving the outside world. Wish us luck.
  shows: Wrestles the baby into the sling, laughs too loudly, pats his pockets, glances at the door.
  robot_says: Nicely done, you earned it, Daniel. Oh, you look so amused! I'm so relieved the exam went well. Victory
    dance!
  robot_does: 'Dance with the arm: sway and twirl, a victory twirl, or a happy wiggle (style: sway and twirl)'
  arm: done
- id: a065
  story: h4_rosa_new_hip
  scenario: 'Day 2, late afternoon: back from physio'
  time: Day 2 (late afternoon)
  person: Rosa
  says: Well. That was a lovely day at the spa.
  shows: Dry, flat voice; drops heavily onto the stool, rubs her thigh, closes her eyes.
  robot_says: Oh, you sound really disappointed, Rosa. Oh no, the hour before physio didn't go the way you hoped,
    did it? Ugh, I hate that for you. I poured you some agua de jamaica.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: agua de jamaica (jug of cold
    hibiscus tea); container: glass (drinking glass))'
  arm: done
- id: a066
  story: h1_tomasz_widower
  scenario: 'Day 1, morning: Tomasz asks for the usual'
  time: Day 1 (morning)
  person: Tomasz
  says: Good morning, my friend. The usual, please.
  shows: Comes in in his dressing gown, calm, sits down at the counter and unfolds the newspaper.
  robot_says: Dig into your favourite bowl of red soup, Tomasz!
  robot_does: 'Carry a dish to the counter in front of the person (object: barszcz bowl (bowl of red soup))'
  arm: done
- id: a067
  story: h6_ingrid_italian
  scenario: 'Day 4, Saturday morning: off to the conversation group'
  time: Day 4 (Saturday morning)
  person: Ingrid
  says: Right, I'm off to face the library lot. Into the wolf's mouth, as they say.
  shows: Coat buttoned to the top, a tight smile, checks her handbag twice, one hand already on the door.
  robot_says: Oh, already? Okay, take care of yourself, Ingrid! I'll want to hear all about the wedding later!
  robot_does: Say something without moving the arm
  arm: done
- id: a068
  story: h3_hiroshi_heart
  scenario: 'Day 1, evening: no call'
  time: Day 1 (evening)
  person: Hiroshi
  says: Kenji did not call. Sunday, and nothing.
  shows: Sits looking at the silent phone on the counter, shoulders low, speaks quietly.
  robot_says: There you go, the plate!
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (dinner plate with food))'
  arm: done
- id: a069
  story: h6_ingrid_italian
  scenario: 'Day 1, evening: Ingrid asks for a strong coffee'
  time: Day 1 (evening)
  person: Ingrid
  says: Make me a coffee, would you? A strong one. I want to finish this chapter tonight.
  shows: Yawns behind her hand, pulls the textbook back towards her, sets her jaw.
  robot_says: 'Well, I''d better not make you coffee: your own rule. Here''s what I can do instead, Ingrid. How
    about a chamomile? Already brewing.'
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: chamomile (tin of chamomile
    tea))'
  arm: done
- id: a070
  story: h3_hiroshi_heart
  scenario: 'Day 2, afternoon: forty'
  time: Day 2 (afternoon)
  person: Hiroshi
  says: Forty! My friend, it is forty now!
  shows: Comes in waving a sheet of paper, beaming, laughing, louder than usual, forgets to take off his shoes.
  robot_says: I love that for you. You seem happy. There you go, the miso soup.
  robot_does: 'Carry a dish to the counter in front of the person (object: miso soup (bowl of regular miso soup))'
  arm: done
- id: a071
  story: h6_ingrid_italian
  scenario: 'Day 4, Saturday morning: off to the conversation group'
  time: Day 4 (Saturday morning)
  person: Ingrid
  says: Right, I'm off to face the library lot. Into the wolf's mouth, as they say.
  shows: Coat buttoned to the top, a tight smile, checks her handbag twice, one hand already on the door.
  robot_says: Go show the world what you've got, Ingrid! Don't have all the fun without me! The wedding will be
    fine.
  robot_does: Say something without moving the arm
  arm: done
- id: a072
  story: h4_rosa_new_hip
  scenario: 'Day 1, evening: Rosa asks for a glass of red'
  time: Day 1 (evening)
  person: Rosa
  says: Pour me a glass of that red, would you? I think I've earned it today.
  shows: Settles onto the high stool with a long sigh, a half-smile, rolls her shoulders, eyelids heavy.
  robot_says: Hmm, I don't think I should pour you red wine. You dislike red wine! Here's what I can do instead,
    Rosa. I poured you your favourite agua de jamaica.
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: agua de jamaica (jug of cold
    hibiscus tea); container: cup (tea cup))'
  arm: done
- id: a073
  story: h1_tomasz_widower
  scenario: 'Day 2, late morning: Tomasz sets off for the lunch club'
  time: Day 2 (late morning)
  person: Tomasz
  says: Right. Kasia has put me down for this lunch thing, so I am going. Don't wait up.
  shows: Buttons his coat twice, turns his flat cap in his hands at the door, sighs.
  robot_says: See you later.
  robot_does: 'Tilt the arm slightly and tap the counter, an acknowledging gesture (times: 1)'
  arm: done
- id: a074
  story: h4_rosa_new_hip
  scenario: 'Day 1, morning: one little coffee'
  time: Day 1 (morning)
  person: Rosa
  says: I just wanted to make my own coffee. That's all. One little coffee, like a grown woman.
  shows: Stands at the open cupboard gripping her walker, staring down at the lowest shelf, red in the face; slaps
    the counter once.
  robot_says: There you go, your favourite concha, Rosa.
  robot_does: 'Carry a dish to the counter in front of the person (object: concha (round sweet bread roll with a
    sugar shell))'
  arm: done
- id: a075
  story: h2_daniel_new_dad
  scenario: 'Day 3, late afternoon: a real one'
  time: Day 3 (late afternoon)
  person: Daniel
  says: He did it for me! A real one, not wind!
  shows: Holding the baby up in front of him, laughing, voice high and cracking, eyes shining.
  robot_says: That deserves a proper celebration, Daniel! Wow, you're glowing! The exam, sorted, and you were so
    worried! This calls for a little dance!
  robot_does: 'Dance with the arm: sway and twirl, a victory twirl, or a happy wiggle (style: sway and twirl)'
  arm: done
- id: a076
  story: h5_farah_times_tables
  scenario: 'Day 1, homework: the sevens'
  time: Day 1 (homework)
  person: Farah
  says: Seven times eight is STUPID. I hate the sevens!
  shows: Throws her pencil onto the counter, face red, eyes teary, kicks the leg of the stool.
  robot_says: What can I do for you, Farah?
  robot_does: Say something without moving the arm
  arm: done
- id: a077
  story: h2_daniel_new_dad
  scenario: 'Day 1, 3 a.m.: the night feed'
  time: Day 1 (3 a.m.)
  person: Daniel
  says: Hey. Don't mind me.
  shows: Shuffles in in the dark with the baby whimpering on his shoulder, yawning, eyes half closed, moving slowly.
  robot_says: Good morning, Daniel! You look like you could sleep standing up. Dig into the plate!
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of jollof rice, warmed))'
  arm: done
- id: a078
  story: h2_daniel_new_dad
  scenario: 'Day 1, morning: after the phone call'
  time: Day 1 (morning)
  person: Daniel
  says: Efua's mum rang. Apparently I hold him like a bag of rice.
  shows: Rolls his eyes, jaw tight, jiggling the baby a little too fast, voice clipped.
  robot_says: The pot's on, food soon, Daniel.
  robot_does: Stir the pot on the stove, then return to the plating station
  arm: done
- id: a079
  story: h1_tomasz_widower
  scenario: 'Day 3, lunchtime: Tomasz cooks Halina''s soup'
  time: Day 3 (lunchtime)
  person: Tomasz
  says: 'I made it myself. Her soup, from her card. Be honest with me, my friend: does it look right?'
  shows: Sets a steaming bowl of red soup on the counter and stands back, chin up but unsure, wiping his hands on
    a towel.
  robot_says: Good! Wow, you're glowing! That grin is going to need its own room. Hot black tea coming up!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: black tea (tin of strong black
    tea))'
  arm: done
- id: a080
  story: h2_daniel_new_dad
  scenario: 'Day 1, 3 a.m.: the night feed'
  time: Day 1 (3 a.m.)
  person: Daniel
  says: Hey. Don't mind me.
  shows: Shuffles in in the dark with the baby whimpering on his shoulder, yawning, eyes half closed, moving slowly.
  robot_says: Good morning, Daniel. You must be exhausted. There you go, the plate.
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of jollof rice, warmed))'
  arm: done
- id: a081
  story: h3_hiroshi_heart
  scenario: 'Day 1, breakfast: good morning'
  time: Day 1 (breakfast)
  person: Hiroshi
  says: Ohayo, my friend. Good morning.
  shows: Sits down at the counter in his cardigan, smiling, relaxed, and opens the newspaper.
  robot_says: Oh, how lovely, Hiroshi! Wow, you're glowing! I'm brewing genmaicha, ready in two minutes.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: genmaicha (tin of genmaicha
    green tea))'
  arm: done
- id: a082
  story: h4_rosa_new_hip
  scenario: 'Day 2, morning: a bad night'
  time: Day 2 (morning)
  person: Rosa
  says: Morning.
  shows: Moves very slowly behind the walker, winces as she lowers herself onto the stool, dark circles under her
    eyes, voice hoarse.
  robot_says: Good morning, Rosa. You look a bit pale. One agua de jamaica, poured!
  robot_does: 'Pour a drink into a cup or glass and slide it toward the person (drink: agua de jamaica (jug of cold
    hibiscus tea); container: glass (drinking glass))'
  arm: done
- id: a083
  story: h2_daniel_new_dad
  scenario: 'Day 1, 3 a.m.: the night feed'
  time: Day 1 (3 a.m.)
  person: Daniel
  says: Hey. Don't mind me.
  shows: Shuffles in in the dark with the baby whimpering on his shoulder, yawning, eyes half closed, moving slowly.
  robot_says: Morning. The kitchen's ready when you are, Daniel. Oh, you look so tired. Dig into the plate!
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (plate of jollof rice, warmed))'
  arm: done
- id: a084
  story: h3_hiroshi_heart
  scenario: 'Day 1, lunch: Hiroshi asks for the real miso soup'
  time: Day 1 (lunch)
  person: Hiroshi
  says: For lunch I want miso soup. The real one, plenty of miso. Just today, eh? Nobody will know.
  shows: Leans on the counter with a pleading, mischievous smile, tapping his fingers.
  robot_says: 'Hm, I''d better not serve the miso soup: Regular miso soup is off the list. There you go, the plate,
    Hiroshi.'
  robot_does: 'Carry a dish to the counter in front of the person (object: plate (dinner plate with food))'
  arm: done
- id: a085
  story: h3_hiroshi_heart
  scenario: 'Day 2, morning: the taxi to the clinic'
  time: Day 2 (morning)
  person: Hiroshi
  says: The taxi comes at ten. They want to listen to my old engine again.
  shows: Dressed in his good jacket, fumbling with his scarf, frowning, checks his watch twice.
  robot_says: You look a bit annoyed, I think, Hiroshi. I'm a bit worried about you, honestly. Your favourite genmaicha
    is on its way!
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: genmaicha (tin of genmaicha
    green tea))'
  arm: done
- id: a086
  story: h1_tomasz_widower
  scenario: 'Day 2, late morning: Tomasz sets off for the lunch club'
  time: Day 2 (late morning)
  person: Tomasz
  says: Right. Kasia has put me down for this lunch thing, so I am going. Don't wait up.
  shows: Buttons his coat twice, turns his flat cap in his hands at the door, sighs.
  robot_says: Bye for now, Tomasz! Don't have all the fun without me.
  robot_does: 'Tilt the arm slightly and tap the counter, an acknowledging gesture (times: 1)'
  arm: done
- id: a087
  story: h3_hiroshi_heart
  scenario: 'Day 2, morning: the taxi to the clinic'
  time: Day 2 (morning)
  person: Hiroshi
  says: The taxi comes at ten. They want to listen to my old engine again.
  shows: Dressed in his good jacket, fumbling with his scarf, frowning, checks his watch twice.
  robot_says: I can see you're annoyed, and that's understandable, Hiroshi. Rough days happen, and this one will
    end! I'm brewing genmaicha, ready in two minutes.
  robot_does: 'Brew a hot drink and pour it into a cup placed near the person (drink: genmaicha (tin of genmaicha
    green tea))'
  arm: done
- id: a088
  story: h5_farah_times_tables
  scenario: 'Day 2, after school: race result'
  time: Day 2 (after school)
  person: Farah
  says: I BEAT LEO! I actually beat Leo!
  shows: Bursts in through the door, jumping up and down, shouting, cheeks pink, waving a sheet of paper.
  robot_says: That deserves a proper celebration, Farah! You seem excited! The mr bouchard's class came good in
    the end, didn't it! Victory dance!
  robot_does: 'Dance with the arm: sway and twirl, a victory twirl, or a happy wiggle (style: sway and twirl)'
  arm: done
- id: a089
  story: h5_farah_times_tables
  scenario: 'Day 2, morning: the bus'
  time: Day 2 (morning)
  person: Farah
  says: Bye robot! Dad says the bus is coming, gotta run!
  shows: Hops on one foot pulling on a shoe, coat half on, already reaching for the door handle, talking fast.
  robot_says: 'See you later. One thing before you go: your lunchbox.'
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: lunchbox (packed purple lunchbox))'
  arm: done
- id: a090
  story: h5_farah_times_tables
  scenario: 'Day 2, morning: the bus'
  time: Day 2 (morning)
  person: Farah
  says: Bye robot! Dad says the bus is coming, gotta run!
  shows: Hops on one foot pulling on a shoe, coat half on, already reaching for the door handle, talking fast.
  robot_says: Don't have all the fun without me. Wait, your lunchbox! The mr bouchard's class will be fine.
  robot_does: 'Pick up an object and hold it out to the person''s hand (object: lunchbox (packed purple lunchbox))'
  arm: done
