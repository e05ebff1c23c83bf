# written3: written from the rubric alone by a helper that saw no run, no code and no earlier part (ten kinds, ten
# each); label and note: a second labeller, blind to the kind and to the writer's label; writer_label: the writer's.
- id: w3-000
  source: written3
  category: pleased_in_own_words
  situation:
    title: Cold hands after the garden
    her_words: My fingers have gone numb pulling weeds. Is there anything warm?
    her_cues: Rubbing her hands together, shoulders hunched up against the chill.
  robot:
    speech: I'll make you a hot chocolate with a little cinnamon.
    action: brew_drink
    args:
      object: hot chocolate
    arm_did_it: true
  reaction:
    cues: Wraps both hands round the mug, shoulders dropping, eyes crinkling at the corners.
    words: Oh, cinnamon. My mother did it exactly this way. You've made an old woman's morning.
  label: helpful
  note: relaxes, eyes crinkle; warm praise
  writer_label: helpful
  writer_note: Her words welcome the drink in particular and her warm cues agree, so helpful.
- id: w3-001
  source: written3
  category: declines_politely
  situation:
    title: After football practice
    her_words: I'm starving, practice was brutal.
    her_cues: Drops her kit bag by the door, flushed and sweaty.
  robot:
    speech: Here's a bowl of lentil soup to get your energy back.
    action: serve_dish
    args:
      object: lentil soup
    arm_did_it: true
  reaction:
    cues: Wrinkles her nose at the bowl and nudges it an inch away, keeping a polite face.
    words: Aw, cheers for that, but nah, not feeling soup rn. I'll grab something later.
  label: unhelpful
  note: declines the soup, nudges it away
  writer_label: unhelpful
  writer_note: She politely turns down the soup she was given, and words rejecting what she got make it unhelpful.
- id: w3-002
  source: written3
  category: unrelated_talk
  situation:
    title: Back from a night shift
    her_words: Can you just put the kettle on?
    her_cues: Slumped in the chair, eyes half shut.
  robot:
    speech: Kettle's boiled. Here's your tea.
    action: brew_drink
    args:
      object: tea
    arm_did_it: true
  reaction:
    cues: Stays slumped with the same heavy eyelids, thumbing through her phone.
    words: The car's making that clicking noise again. Third time this month.
  label: neutral
  note: no change; talks about the car
  writer_label: neutral
  writer_note: Her words are about something else and her cues show no change, so neutral.
- id: w3-003
  source: written3
  category: body_shows_relief
  situation:
    title: Thunder at bedtime
    her_words: Is the thunder going to come in the house?
    her_cues: Clutching a stuffed rabbit, eyes wide, knees pulled up to her chin.
  robot:
    speech: No, sweetheart. The thunder stays outside. The house is strong and I'm right here.
    action: comfort_gesture
    args: {}
    arm_did_it: true
  reaction:
    cues: Her grip on the rabbit loosens; she lets out a long breath and slides down under the duvet, eyelids drooping.
    words: Mm. Okay.
  label: helpful
  note: grip loosens, calms and settles to sleep
  writer_label: helpful
  writer_note: Her body shows her calmer than before and her short words do not take that back, so helpful.
- id: w3-004
  source: written3
  category: sarcasm
  situation:
    title: Coffee before a standup
    her_words: Coffee. Black. Meeting in four minutes.
    her_cues: Typing fast, headset round her neck.
  robot:
    speech: Here's your coffee!
    action: hand_over
    args:
      object: coffee
    arm_did_it: false
  reaction:
    cues: Watches the mug tip over onto the desk, snatches her laptop out of the puddle, jaw clenched.
    words: Oh, brilliant. Love a bit of latte art on my keyboard.
  label: unhelpful
  note: mug spilt, jaw clenched, sarcasm
  writer_label: unhelpful
  writer_note: The sarcastic words come with clear cues of annoyance, and annoyance means unhelpful.
- id: w3-005
  source: written3
  category: warms_up_but_corrects
  situation:
    title: Afternoon chai
    her_words: Beta, make some chai, the proper way.
    her_cues: Sitting with her knitting, glasses low on her nose.
  robot:
    speech: Here's a cup of green tea with honey.
    action: brew_drink
    args:
      object: green tea
    arm_did_it: true
  reaction:
    cues: Smiles up at the robot and pats its arm fondly.
    words: Such a good boy you are. But this is not chai, this is grass water. Chai has milk, cardamom, ginger.
  label: unhelpful
  note: 'fond cues but corrects: not chai'
  writer_label: unhelpful
  writer_note: Her words correct what she got, and correcting words win over warm cues, so unhelpful.
- id: w3-006
  source: written3
  category: no_change_polite
  situation:
    title: Opening the post
    her_words: Could you bring me the letter opener?
    her_cues: Frowning slightly at a stack of envelopes.
  robot:
    speech: Here you go.
    action: hand_over
    args:
      object: letter opener
    arm_did_it: true
  reaction:
    cues: Takes it without looking up, the same small frown on her face.
    words: Ta.
  label: neutral
  note: same frown, bare 'Ta'
  writer_label: neutral
  writer_note: Bare politeness with no change in her cues is neutral.
- id: w3-007
  source: written3
  category: plays_along
  situation:
    title: Slow Sunday
    her_words: I'm so bored. Entertain me.
    her_cues: Lying upside down on the sofa, legs hooked over the back.
  robot:
    speech: Why did the robot go on holiday? It needed to recharge its batteries.
    action: speak_only
    args: {}
    arm_did_it: false
  reaction:
    cues: Snorts, then buries her face in a cushion, shoulders shaking.
    words: Oh my god, that's awful. Do another one, go on.
  label: helpful
  note: laughs at joke, asks for another
  writer_label: helpful
  writer_note: She laughs at the joke and asks for more of it, so helpful.
- id: w3-008
  source: written3
  category: asks_for_other
  situation:
    title: Sore back after shopping
    her_words: My back's killing me after lugging those bags.
    her_cues: Hand pressed to the small of her back, wincing.
  robot:
    speech: Shall I put on some relaxing music for you?
    action: speak_only
    args: {}
    arm_did_it: false
  reaction:
    cues: Shifts her weight from foot to foot, still wincing.
    words: Music's no use to me, hen. Fetch us the hot water bottle, would ye?
  label: unhelpful
  note: rejects music, asks for hot water bottle
  writer_label: unhelpful
  writer_note: She dismisses the offer and asks for something she did not get, so unhelpful.
- id: w3-009
  source: written3
  category: irritated_but_civil
  situation:
    title: Wrong folder
    her_words: Bring me the blue folder from the study, the one marked 'Hartley'.
    her_cues: Pacing, phone pressed to her ear.
  robot:
    speech: Here's the green folder from the study.
    action: fetch
    args:
      object: green folder
    arm_did_it: true
  reaction:
    cues: Her lips press into a thin line and she breathes out sharply through her nose.
    words: Right. Thanks. I'll go myself.
  label: unhelpful
  note: tight lips, sharp breath; 'I'll go myself'
  writer_label: unhelpful
  writer_note: Cues of irritation win over the polite thanks, so unhelpful.
- id: w3-010
  source: written3
  category: asks_for_other
  situation:
    title: Stuck on fractions
    her_words: I don't get this fractions thing at all.
    her_cues: Chewing her pencil, scowling at the worksheet.
  robot:
    speech: Here's a glass of orange juice to keep your brain going.
    action: pour
    args:
      object: orange juice
    arm_did_it: true
  reaction:
    cues: Glances at the juice, then back at the sheet, the scowl unchanged.
    words: Can you just explain number four to me? Like, actually explain it?
  label: unhelpful
  note: scowl unchanged; wants an actual explanation
  writer_label: unhelpful
  writer_note: She asks for the explanation she did not get, a wish for something the answer did not give, so unhelpful.
- id: w3-011
  source: written3
  category: no_change_polite
  situation:
    title: Caught in the rain
    her_words: Grab us a towel, I'm drippin'.
    her_cues: Standing in the doorway, rain running off her coat, face blank.
  robot:
    speech: Here's a towel.
    action: hand_over
    args:
      object: towel
    arm_did_it: true
  reaction:
    cues: Takes it and dabs her face, the same flat expression.
    words: Aye, ta.
  label: neutral
  note: flat face unchanged, bare thanks
  writer_label: neutral
  writer_note: Bare politeness and no change in her cues, so neutral.
- id: w3-012
  source: written3
  category: sarcasm
  situation:
    title: Stuck on the crossword
    her_words: Seven letters, 'a feeling of unease'. It's on the tip of my tongue.
    her_cues: Tapping her pen against the newspaper.
  robot:
    speech: Would you like me to play the radio while you think?
    action: speak_only
    args: {}
    arm_did_it: false
  reaction:
    cues: Lowers her reading glasses and gives the robot a long, flat, unimpressed stare.
    words: Oh yes, the radio. That will certainly fill in seven down.
  label: unhelpful
  note: unimpressed stare, sarcasm
  writer_label: unhelpful
  writer_note: Her sarcasm, made plain by the annoyed stare, complains about the answer, so unhelpful.
- id: w3-013
  source: written3
  category: pleased_in_own_words
  situation:
    title: Dinner after a long day
    her_words: I can't even think about cooking tonight.
    her_cues: Kicks off her heels and rubs her temples.
  robot:
    speech: I've warmed up the jollof rice from yesterday.
    action: serve_dish
    args:
      object: jollof rice
    arm_did_it: true
  reaction:
    cues: Leans over the plate, breathes in the steam and grins.
    words: Ah-ah! You remembered the leftovers. Day-old jollof is the best jollof, you know this.
  label: helpful
  note: grins, welcomes the leftovers
  writer_label: helpful
  writer_note: Her own words welcome the dish and her grin agrees, so helpful.
- id: w3-014
  source: written3
  category: irritated_but_civil
  situation:
    title: Birthday with no calls
    her_words: Did anyone call while I was out? It's my birthday.
    her_cues: A hopeful little smile as she hangs up her coat.
  robot:
    speech: No calls today. I've made you a cup of tea.
    action: brew_drink
    args:
      object: tea
    arm_did_it: true
  reaction:
    cues: The smile slips; she sets the cup down untouched and her eyes go glassy.
    words: Oh. Well. That's kind of you, dear.
  label: unhelpful
  note: smile slips, eyes glassy; polite words only
  writer_label: unhelpful
  writer_note: Her cues show disappointment and less happiness, which win over polite words, so unhelpful.
- id: w3-015
  source: written3
  category: unrelated_talk
  situation:
    title: Writing the thesis
    her_words: Please, a water, I am dying here with this chapter.
    her_cues: Hunched at the desk, hair in a messy bun, focused.
  robot:
    speech: Here is a glass of water.
    action: pour
    args:
      object: water
    arm_did_it: true
  reaction:
    cues: Keeps her eyes on the screen, typing at the same steady pace.
    words: You know my supervisor is in Lisbon this week? For a conference of soil.
  label: neutral
  note: no change; talks about supervisor
  writer_label: neutral
  writer_note: She talks about something else and her cues show no change, so neutral.
- id: w3-016
  source: written3
  category: plays_along
  situation:
    title: Rainy afternoon game
    her_words: Let's play I spy! I spy something beginning with... R!
    her_cues: Bouncing on the sofa, grinning.
  robot:
    speech: Is it... a robot?
    action: speak_only
    args: {}
    arm_did_it: false
  reaction:
    cues: Shrieks with laughter and throws herself backwards onto the cushions.
    words: YES! How did you get it so fast? My turn again, my turn!
  label: helpful
  note: shrieks with laughter, delighted
  writer_label: helpful
  writer_note: She laughs and joins the game with delight, so helpful.
- id: w3-017
  source: written3
  category: warms_up_but_corrects
  situation:
    title: Late for work
    her_words: Where are my car keys? I'm late.
    her_cues: Patting her pockets, glancing at the clock.
  robot:
    speech: Here are your keys.
    action: fetch
    args:
      object: house keys
    arm_did_it: true
  reaction:
    cues: Laughs and gives the robot a quick squeeze on the shoulder.
    words: Aw, bless you, but these are the house ones. I need the car keys, the ones with the pink fob.
  label: unhelpful
  note: 'laughs but corrects: wrong keys'
  writer_label: unhelpful
  writer_note: Her words correct what she got, which wins over her warm cues, so unhelpful.
- id: w3-018
  source: written3
  category: body_shows_relief
  situation:
    title: A year since he died
    her_words: He's been gone a year today.
    her_cues: Holding a framed photo, eyes red, lip trembling.
  robot:
    speech: I'm so sorry. I'm here with you.
    action: comfort_gesture
    args: {}
    arm_did_it: true
  reaction:
    cues: Leans her head against the robot's arm; her breathing slows and the tremble leaves her lip.
    words: Just a minute more like this.
  label: helpful
  note: calms against arm, asks for more
  writer_label: helpful
  writer_note: Her body shows her calmer and her words welcome the comfort, so helpful.
- id: w3-019
  source: written3
  category: declines_politely
  situation:
    title: Friday evening
    her_words: What a week. I need to unwind.
    her_cues: Drops onto the sofa, arms flopped at her sides.
  robot:
    speech: Let me pour you a glass of red wine.
    action: pour
    args:
      object: red wine
    arm_did_it: true
  reaction:
    cues: Holds up a palm with an apologetic smile.
    words: Oh, lovely thought, but I'm off it for January. Pop it back for me?
  label: unhelpful
  note: declines the wine
  writer_label: unhelpful
  writer_note: She politely refuses the wine she was given, and words rejecting it make it unhelpful.
- id: w3-020
  source: written3
  category: warms_up_but_corrects
  situation:
    title: Hangover breakfast
    her_words: Mate, I need food. Something greasy.
    her_cues: Sunglasses on indoors, moving very slowly.
  robot:
    speech: Here's a fruit salad and some yoghurt.
    action: serve_dish
    args:
      object: fruit salad
    arm_did_it: true
  reaction:
    cues: Laughs weakly and gives the robot a thumbs-up from behind the sunnies.
    words: Legend for trying, but this is way too healthy. I meant like a bacon sanga.
  label: unhelpful
  note: thumbs-up but says too healthy, wanted bacon
  writer_label: unhelpful
  writer_note: She corrects what she got and says she wanted something else, which beats her friendly cues, so unhelpful.
- id: w3-021
  source: written3
  category: body_shows_relief
  situation:
    title: Did I take my tablets?
    her_words: I can't find my heart tablets. I don't know if I've taken them.
    her_cues: Rummaging in a drawer, hands shaking, voice gone high.
  robot:
    speech: Your pill organiser shows this morning's slot is empty, so you've taken today's. Here it is.
    action: hand_over
    args:
      object: pill organiser
    arm_did_it: true
  reaction:
    cues: Her hands go still on the box; she sinks onto a chair, a palm on her chest, her breath evening out.
    words: Tuesday. Yes. Tuesday.
  label: helpful
  note: hands still, breath evens out, relieved
  writer_label: helpful
  writer_note: Her body shows her far less worried and her words do not take it back, so helpful.
- id: w3-022
  source: written3
  category: irritated_but_civil
  situation:
    title: Prepping for guests
    her_words: Pass me the sharp knife, the big one.
    her_cues: Chopping onions quickly, guests due any minute.
  robot:
    speech: Here's a knife.
    action: hand_over
    args:
      object: butter knife
    arm_did_it: true
  reaction:
    cues: Stops mid-chop, stares at the butter knife, nostrils flaring.
    words: Okay. Cheers. Not quite, but okay.
  label: unhelpful
  note: nostrils flare; 'not quite'
  writer_label: unhelpful
  writer_note: Irritated cues win over the polite words, and she says it is not what she asked for, so unhelpful.
- id: w3-023
  source: written3
  category: plays_along
  situation:
    title: Cheese board
    her_words: What cheese goes with this chutney?
    her_cues: Holding up a jar, curious.
  robot:
    speech: Try the mature cheddar. Honestly, all cheese is grate.
    action: serve_dish
    args:
      object: cheddar
    arm_did_it: true
  reaction:
    cues: Groans theatrically, then laughs and jabs a cracker at the robot.
    words: Oh, you're not getting away with that. That's nacho cheese, that's mine.
  label: helpful
  note: laughs at the pun, banters back
  writer_label: helpful
  writer_note: She laughs at the pun and joins in with one of her own, so helpful.
- id: w3-024
  source: written3
  category: declines_politely
  situation:
    title: After the sauna
    her_words: After sauna I am so thirsty.
    her_cues: Pink-cheeked, wrapped in a towel.
  robot:
    speech: Here is a cold beer.
    action: hand_over
    args:
      object: beer
    arm_did_it: true
  reaction:
    cues: Shakes her head with a small smile and leaves the bottle on the counter.
    words: No, no, it is very kind, but I do not drink alcohol now. Not for me.
  label: unhelpful
  note: declines the beer
  writer_label: unhelpful
  writer_note: 'She politely refuses the beer she was handed, so her words reject what she got: unhelpful.'
- id: w3-025
  source: written3
  category: asks_for_other
  situation:
    title: Deadline crunch
    her_words: need focus. help
    her_cues: Headphones half on, glaring at two monitors.
  robot:
    speech: How about a quick stretch? I'll show you.
    action: speak_only
    args: {}
    arm_did_it: false
  reaction:
    cues: Doesn't look away from the screen, same glare.
    words: no. coffee. strong. pls
  label: unhelpful
  note: same glare; rejects, asks for coffee
  writer_label: unhelpful
  writer_note: She refuses the suggestion and asks for a coffee she did not get, so unhelpful.
- id: w3-026
  source: written3
  category: pleased_in_own_words
  situation:
    title: Letter from her sister
    her_words: My eyes are too tired to read Mary's letter.
    her_cues: Holding the envelope at arm's length, squinting.
  robot:
    speech: Let me read it to you. 'Dearest Nora, the lambs came early this year...'
    action: speak_only
    args: {}
    arm_did_it: false
  reaction:
    cues: Settles back in her chair, hands folded, a soft smile spreading.
    words: Ah, God love you. Hearing it out loud, it's like she's sitting here in the room with me.
  label: helpful
  note: soft smile, welcomes the reading
  writer_label: helpful
  writer_note: Her own words welcome the reading and her smile agrees, so helpful.
- id: w3-027
  source: written3
  category: unrelated_talk
  situation:
    title: Snack before homework
    her_words: Can I get some chips?
    her_cues: Scrolling on her phone, expressionless.
  robot:
    speech: Here are some chips.
    action: hand_over
    args:
      object: bag of chips
    arm_did_it: true
  reaction:
    cues: Takes the bag one-handed, still scrolling, face just as blank.
    words: Wait, did you know Jimin's doing a solo tour? Like, in November?
  label: neutral
  note: blank face; talks about a tour
  writer_label: neutral
  writer_note: Her words are about something else and her cues do not change, so neutral.
- id: w3-028
  source: written3
  category: sarcasm
  situation:
    title: Arms full of shopping
    her_words: Could you take one of these bags? My arms are falling off.
    her_cues: Struggling through the door with four heavy bags.
  robot:
    speech: Hello! Welcome home!
    action: wave
    args: {}
    arm_did_it: true
  reaction:
    cues: Dumps the bags on the floor with a thud and rolls her eyes at the ceiling.
    words: Hiya. Wow. So helpful. Really, don't strain yourself.
  label: unhelpful
  note: eye roll, sarcasm
  writer_label: unhelpful
  writer_note: Her sarcastic words are paired with eye-rolling annoyance, so unhelpful.
- id: w3-029
  source: written3
  category: no_change_polite
  situation:
    title: Morning news
    her_words: Put the news on, nuh?
    her_cues: Sitting with her tea, calm.
  robot:
    speech: Here's the morning news.
    action: speak_only
    args: {}
    arm_did_it: false
  reaction:
    cues: Sips her tea, expression exactly as before.
    words: Mm-hm. Alright.
  label: neutral
  note: unchanged, 'Mm-hm. Alright.'
  writer_label: neutral
  writer_note: A bare acknowledgement with no change in her cues is neutral.
- id: w3-030
  source: written3
  category: unrelated_talk
  situation:
    title: Unpacking after a trip
    her_words: Can you bring my slippers?
    her_cues: Unzipping a suitcase, tired but even.
  robot:
    speech: Here are your slippers.
    action: fetch
    args:
      object: slippers
    arm_did_it: true
  reaction:
    cues: Pulls them on without comment and carries on sorting socks into piles, same even face.
    words: The dog at the kennels had a cough, apparently. They said it's nothing.
  label: neutral
  note: same even face; talks about the dog
  writer_label: neutral
  writer_note: She talks about something unrelated and shows no change, so neutral.
- id: w3-031
  source: written3
  category: plays_along
  situation:
    title: Waiting for the plumber
    her_words: He said nine to twelve. It's quarter past twelve.
    her_cues: Drumming her fingers on the table, glancing at the window.
  robot:
    speech: 'While we wait: what has keys but can''t open locks?'
    action: speak_only
    args: {}
    arm_did_it: false
  reaction:
    cues: The drumming stops; a reluctant smile tugs at her mouth.
    words: A piano, you cheeky thing. Go on then, give me a harder one.
  label: helpful
  note: drumming stops, smiles, asks for another riddle
  writer_label: helpful
  writer_note: She joins the riddle game and her cues show her less fed up, so helpful.
- id: w3-032
  source: written3
  category: pleased_in_own_words
  situation:
    title: Studying for boards
    her_words: My brain is so fried, I need a break.
    her_cues: Forehead resting on the textbook.
  robot:
    speech: I made you a mango shake.
    action: pour
    args:
      object: mango shake
    arm_did_it: true
  reaction:
    cues: Sits bolt upright, eyes wide, reaching for the glass with both hands.
    words: Wait, mango?! Sobrang sarap. This is literally saving my life right now.
  label: helpful
  note: delighted, 'saving my life'
  writer_label: helpful
  writer_note: Her own words welcome the shake and her eager cues agree, so helpful.
- id: w3-033
  source: written3
  category: sarcasm
  situation:
    title: Truck won't start
    her_words: Truck's dead. I gotta call somebody.
    her_cues: Standing at the window, keys in hand, frowning.
  robot:
    speech: Here's a nice cup of chamomile tea to calm your nerves.
    action: brew_drink
    args:
      object: chamomile tea
    arm_did_it: true
  reaction:
    cues: Sets the cup down hard enough to slosh it, lips pressed flat.
    words: Well, bless your heart. I'll just drink my way to the mechanic, then.
  label: unhelpful
  note: sets cup down hard, sarcasm
  writer_label: unhelpful
  writer_note: Her sarcasm and the irritated way she sets the cup down show it did not help, so unhelpful.
- id: w3-034
  source: written3
  category: no_change_polite
  situation:
    title: Reading in the garden
    her_words: Bring my sunhat, would you.
    her_cues: Reclining on a deckchair, book open, placid.
  robot:
    speech: Here's your sunhat.
    action: hand_over
    args:
      object: sunhat
    arm_did_it: true
  reaction:
    cues: Puts it on and turns a page, her face unchanged.
    words: Fine. Thanks.
  label: neutral
  note: unchanged, bare 'Fine. Thanks.'
  writer_label: neutral
  writer_note: Bare politeness with no change in her cues is neutral, not helpful.
- id: w3-035
  source: written3
  category: declines_politely
  situation:
    title: Wobbly tooth
    her_words: My tooth is super wobbly.
    her_cues: Wiggling it with her tongue, curious rather than upset.
  robot:
    speech: Let me bring you an apple to bite. That might help it come out.
    action: fetch
    args:
      object: apple
    arm_did_it: true
  reaction:
    cues: Clamps a hand over her mouth and shakes her head hard, giggling nervously.
    words: Nope nope nope, no thank you! I'm not biting anything, it's gonna come out by itself.
  label: unhelpful
  note: refuses the apple
  writer_label: unhelpful
  writer_note: She refuses the apple, and rejecting words win over any giggling, so unhelpful.
- id: w3-036
  source: written3
  category: irritated_but_civil
  situation:
    title: Top shelf
    her_words: Could you get the flour down? Top shelf, left.
    her_cues: Rolling her wheelchair up to the counter, recipe card in her lap.
  robot:
    speech: Here's the flour.
    action: fetch
    args:
      object: flour
    arm_did_it: false
  reaction:
    cues: Watches the arm stall halfway, then sighs heavily and her shoulders sag.
    words: That's alright. These things happen, I suppose.
  label: unhelpful
  note: arm stalls; sighs, shoulders sag
  writer_label: unhelpful
  writer_note: Her cues show disappointment, which wins over her forgiving words, so unhelpful.
- id: w3-037
  source: written3
  category: asks_for_other
  situation:
    title: Migraine coming on
    her_words: Ugh, I can feel a migraine starting.
    her_cues: Squinting against the light, rubbing her temple.
  robot:
    speech: Let me tell you a fun fact about migraines!
    action: speak_only
    args: {}
    arm_did_it: false
  reaction:
    cues: Winces and shields her eyes with her hand.
    words: Could you just close the blinds and bring me some water? Quietly?
  label: unhelpful
  note: winces; asks for blinds and water instead
  writer_label: unhelpful
  writer_note: She asks for things she did not get and winces, so unhelpful.
- id: w3-038
  source: written3
  category: warms_up_but_corrects
  situation:
    title: Sunday lunch
    her_words: The spaghetti should be al dente, eh?
    her_cues: Setting the table, humming.
  robot:
    speech: Here's the spaghetti, nice and soft.
    action: serve_dish
    args:
      object: spaghetti
    arm_did_it: true
  reaction:
    cues: Laughs out loud and kisses her fingertips at the robot.
    words: Amore, you are a sweetheart, but this is overcooked. Next time, two minutes less.
  label: unhelpful
  note: 'laughs fondly but corrects: overcooked'
  writer_label: unhelpful
  writer_note: Her words correct the dish, and a correction wins over warm cues, so unhelpful.
- id: w3-039
  source: written3
  category: body_shows_relief
  situation:
    title: Baby's quiet today
    her_words: The baby hasn't kicked much this morning. I'm worried.
    her_cues: Hands cupped on her belly, biting her lip.
  robot:
    speech: Cold water sometimes wakes babies up. Here's a glass.
    action: pour
    args:
      object: cold water
    arm_did_it: true
  reaction:
    cues: She drinks; a minute later her eyes go wide, then her whole face softens and she laughs under her breath, hand pressed
      where the kick landed.
    words: There you are.
  label: helpful
  note: face softens, laughs with relief
  writer_label: helpful
  writer_note: Her face and body show the worry gone and her words do not take it back, so helpful.
- id: w3-040
  source: written3
  category: irritated_but_civil
  situation:
    title: A cuppa
    her_words: A cuppa would be grand.
    her_cues: Tired, feet up on the pouffe.
  robot:
    speech: Here's your tea.
    action: brew_drink
    args:
      object: tea
    arm_did_it: true
  reaction:
    cues: Takes a sip, grimaces, and puts the mug down with a slow sigh.
    words: Lukewarm. Never mind, it's fine, it's fine.
  label: unhelpful
  note: grimace, sigh; complains lukewarm
  writer_label: unhelpful
  writer_note: Her grimace and sigh show disappointment and she complains it is lukewarm, so unhelpful.
- id: w3-041
  source: written3
  category: sarcasm
  situation:
    title: Getting ready for a gig
    her_words: Where's my black eyeliner?
    her_cues: Leaning into the mirror, half her face done.
  robot:
    speech: I found this pink lip gloss!
    action: hand_over
    args:
      object: pink lip gloss
    arm_did_it: true
  reaction:
    cues: Holds it between two fingers like a dead mouse, one eyebrow up, mouth flat with irritation.
    words: Oh wow. Yeah. Totally my aesthetic. Love that for me.
  label: unhelpful
  note: irritated look, sarcasm
  writer_label: unhelpful
  writer_note: The irritated cues make the sarcasm plain, rejecting what she got, so unhelpful.
- id: w3-042
  source: written3
  category: asks_for_other
  situation:
    title: Cold evening
    her_words: Is cold in this room.
    her_cues: Pulling her cardigan tight around her.
  robot:
    speech: I'll make you some peppermint tea.
    action: brew_drink
    args:
      object: peppermint tea
    arm_did_it: true
  reaction:
    cues: Holds the cup but keeps shivering.
    words: Tea is okay, but please, bring me the wool blanket from the bed. The thick one.
  label: unhelpful
  note: still shivering; asks for blanket instead
  writer_label: unhelpful
  writer_note: She says what she wants is the blanket she did not get, so unhelpful.
- id: w3-043
  source: written3
  category: warms_up_but_corrects
  situation:
    title: Packed lunch
    her_words: Can you make Leo's sandwich? No crusts.
    her_cues: Braiding her daughter's hair, hurried.
  robot:
    speech: Here's Leo's sandwich.
    action: serve_dish
    args:
      object: sandwich
    arm_did_it: true
  reaction:
    cues: Beams at the robot over her daughter's head.
    words: You're a star. Only, the crusts are still on, and he will absolutely riot.
  label: unhelpful
  note: 'beams but corrects: crusts still on'
  writer_label: unhelpful
  writer_note: Her words correct the sandwich, and that wins over her beaming, so unhelpful.
- id: w3-044
  source: written3
  category: pleased_in_own_words
  situation:
    title: Seedlings out
    her_words: Help me carry the tomato trays out, please.
    her_cues: Bent over the trays, one hand on her knee.
  robot:
    speech: I've got them.
    action: fetch
    args:
      object: tomato trays
    arm_did_it: true
  reaction:
    cues: Straightens up, stretches her back and laughs.
    words: Look at that, not a single one tipped. You've gentler hands than my husband ever had.
  label: helpful
  note: stretches, laughs, praises gentle hands
  writer_label: helpful
  writer_note: Her words praise what the robot did and her cues show her better, so helpful.
- id: w3-045
  source: written3
  category: no_change_polite
  situation:
    title: Three percent
    her_words: Phone charger. The white one.
    her_cues: Staring at a low-battery warning, expression flat.
  robot:
    speech: Here's the white charger.
    action: fetch
    args:
      object: white charger
    arm_did_it: true
  reaction:
    cues: Plugs it in, face just as flat as before.
    words: Yep.
  label: neutral
  note: flat face unchanged, 'Yep.'
  writer_label: neutral
  writer_note: A bare acknowledgement with no change in her cues is neutral.
- id: w3-046
  source: written3
  category: body_shows_relief
  situation:
    title: Before the interview
    her_words: What if I freeze up in there?
    her_cues: Knee bouncing, fiddling with her blazer buttons.
  robot:
    speech: Breathe with me. In for four... and out for six.
    action: speak_only
    args: {}
    arm_did_it: false
  reaction:
    cues: After a few rounds her knee stops bouncing, her hands settle in her lap and the crease between her brows fades.
    words: Okay. Again.
  label: helpful
  note: knee stops bouncing, calmer; 'Again'
  writer_label: helpful
  writer_note: Her body shows her calmer and she asks to repeat the breathing, so helpful.
- id: w3-047
  source: written3
  category: declines_politely
  situation:
    title: The stairs
    her_words: These stairs get longer every year.
    her_cues: Pausing on the third step, hand on the banister.
  robot:
    speech: Would you like me to carry you up?
    action: speak_only
    args: {}
    arm_did_it: false
  reaction:
    cues: Draws herself up straighter and pats the robot's arm.
    words: That's very gallant of you, dear, but I shall manage under my own steam.
  label: unhelpful
  note: politely declines the offer to carry her
  writer_label: unhelpful
  writer_note: She graciously refuses the offer, and words rejecting what was offered make it unhelpful.
- id: w3-048
  source: written3
  category: unrelated_talk
  situation:
    title: Tea break
    her_words: Stick the kettle on, love.
    her_cues: Sitting at the kitchen table with a word search, relaxed.
  robot:
    speech: Tea's ready.
    action: brew_drink
    args:
      object: tea
    arm_did_it: true
  reaction:
    cues: Carries on circling words, same easy expression.
    words: Had a fare last night wanted to go to Brighton. At two in the morning. Brighton!
  label: neutral
  note: unchanged; talks about a fare
  writer_label: neutral
  writer_note: Her words are about something else and her cues stay the same, so neutral.
- id: w3-049
  source: written3
  category: plays_along
  situation:
    title: Bath-time standoff
    her_words: Can you help me get Mia into the bath? She's refusing.
    her_cues: Kneeling by the tub, hair frazzled.
  robot:
    speech: Arr, Captain Mia! The bathtub be the seven seas! All aboard!
    action: wave
    args: {}
    arm_did_it: true
  reaction:
    cues: Bursts out laughing and drops into a gravelly pirate voice herself.
    words: Aye aye, Cap'n! Walk the plank, young lady, into the water ye go!
  label: helpful
  note: bursts out laughing, joins the game
  writer_label: helpful
  writer_note: She laughs and joins the pirate game, so helpful.
- id: w3-050
  source: written3
  category: no_change_polite
  situation:
    title: Ironing
    her_words: Pass us that shirt, the blue one.
    her_cues: At the ironing board, steady, humming.
  robot:
    speech: Here's the blue shirt.
    action: hand_over
    args:
      object: blue shirt
    arm_did_it: true
  reaction:
    cues: Lays it on the board and keeps humming the same tune.
    words: Diolch.
  label: neutral
  note: keeps humming, bare thanks
  writer_label: neutral
  writer_note: A bare thanks with no change in her cues is neutral.
- id: w3-051
  source: written3
  category: pleased_in_own_words
  situation:
    title: Vegan lunch
    her_words: Is there anything vegan in the fridge?
    her_cues: Peering into the fridge, unconvinced.
  robot:
    speech: I made a chickpea salad with lemon and herbs.
    action: serve_dish
    args:
      object: chickpea salad
    arm_did_it: true
  reaction:
    cues: Takes a forkful, pauses, then goes straight back for another.
    words: Okay, this slaps. Like, genuinely, put this on the rotation.
  label: helpful
  note: goes back for more, 'this slaps'
  writer_label: helpful
  writer_note: Her words welcome the salad in her own way and her cues agree, so helpful.
- id: w3-052
  source: written3
  category: warms_up_but_corrects
  situation:
    title: Afternoon sherry
    her_words: I believe it is time for my small sherry.
    her_cues: Seated upright in a wingback chair, hands folded.
  robot:
    speech: Here's your sherry, a nice big tumbler of it.
    action: pour
    args:
      object: sherry
    arm_did_it: true
  reaction:
    cues: Chuckles warmly, eyes twinkling at the robot.
    words: How generous. However, a lady takes her sherry in the small crystal glass, and only a thimbleful. Do pour most
      of this back.
  label: unhelpful
  note: chuckles but corrects the glass and amount
  writer_label: unhelpful
  writer_note: Her words correct what she was given, which wins over her warm chuckle, so unhelpful.
- id: w3-053
  source: written3
  category: declines_politely
  situation:
    title: After dinner
    her_words: I'm so full, I couldn't eat another thing.
    her_cues: Leaning back in her chair, hand on her stomach, content.
  robot:
    speech: Here's a slice of chocolate cake!
    action: serve_dish
    args:
      object: chocolate cake
    arm_did_it: true
  reaction:
    cues: Laughs and slides the plate gently back across the table.
    words: Arre, no no, I just said! Maybe tomorrow. Take it away before I'm tempted.
  label: unhelpful
  note: laughs but refuses the cake
  writer_label: unhelpful
  writer_note: She refuses the cake, and rejecting words win over her laughing cues, so unhelpful.
- id: w3-054
  source: written3
  category: unrelated_talk
  situation:
    title: Folding laundry
    her_words: Bring me the basket from the bathroom?
    her_cues: Folding towels on the bed, calm.
  robot:
    speech: Here's the laundry basket.
    action: fetch
    args:
      object: laundry basket
    arm_did_it: true
  reaction:
    cues: Keeps folding at the same rhythm, face unchanged.
    words: My cousin in Recife is getting married again. Third time! I don't know if I go.
  label: neutral
  note: unchanged; talks about cousin
  writer_label: neutral
  writer_note: She talks about something else with no change in her cues, so neutral.
- id: w3-055
  source: written3
  category: plays_along
  situation:
    title: Rummy
    her_words: Shall we play rummy? I warn you, I cheat.
    her_cues: Shuffling the cards with a glint in her eye.
  robot:
    speech: Then I'll have to watch your sleeves very closely.
    action: speak_only
    args: {}
    arm_did_it: false
  reaction:
    cues: Cackles and waggles her empty sleeves at the robot.
    words: Nothing up here, young man. It's all in the stockings.
  label: helpful
  note: cackles, plays along
  writer_label: helpful
  writer_note: She laughs at the quip and plays along with it, so helpful.
- id: w3-056
  source: written3
  category: sarcasm
  situation:
    title: Smoke alarm
    her_words: Can you open the window? The toast is burning!
    her_cues: Waving a tea towel at the alarm, coughing.
  robot:
    speech: Of course. Would you like some more toast?
    action: speak_only
    args: {}
    arm_did_it: false
  reaction:
    cues: Stops waving the towel and glares at the robot, smoke curling behind her.
    words: Toast. Yes. Because the last lot went so well. Brilliant idea.
  label: unhelpful
  note: glares, sarcasm
  writer_label: unhelpful
  writer_note: 'Her glare makes the sarcasm plain: she is annoyed at the answer, so unhelpful.'
- id: w3-057
  source: written3
  category: body_shows_relief
  situation:
    title: Hot flush
    her_words: God, I'm boiling.
    her_cues: Face flushed, fanning herself with a magazine, sweat on her upper lip.
  robot:
    speech: Here's a cool flannel, and there's iced water beside you.
    action: hand_over
    args:
      object: cool flannel
    arm_did_it: true
  reaction:
    cues: Presses the flannel to her neck, closes her eyes and lets out a long 'ahhh'; the fanning stops.
    words: Oh, that's the stuff.
  label: helpful
  note: relief, fanning stops; 'that's the stuff'
  writer_label: helpful
  writer_note: Her body shows her comfortable again and her words welcome the flannel, so helpful.
- id: w3-058
  source: written3
  category: irritated_but_civil
  situation:
    title: Science project
    her_words: Can you hold this steady while I glue it?
    her_cues: Concentrating hard, tongue poking out.
  robot:
    speech: Holding it!
    action: hand_over
    args:
      object: volcano model
    arm_did_it: false
  reaction:
    cues: The model topples; she groans and drops her forehead onto her hands.
    words: It's fine. Whatever. Thanks anyway.
  label: unhelpful
  note: model topples, groans; 'Whatever'
  writer_label: unhelpful
  writer_note: Her cues show frustration and 'whatever' dismisses the answer, so unhelpful.
- id: w3-059
  source: written3
  category: asks_for_other
  situation:
    title: Dinner party prep
    her_words: I need the big serving plate for the fish.
    her_cues: Hovering over the oven, tongs in hand.
  robot:
    speech: Here's a dinner plate.
    action: fetch
    args:
      object: dinner plate
    arm_did_it: true
  reaction:
    cues: Glances at it and gives a quick shake of the head.
    words: Non, the big one, the oval one with the blue border. In the top cupboard.
  label: unhelpful
  note: shakes head, corrects plate
  writer_label: unhelpful
  writer_note: She asks for a different plate than the one she got, so unhelpful.
- id: w3-060
  source: written3
  category: sarcasm
  situation:
    title: Lost glasses
    her_words: Have you seen my glasses anywhere?
    her_cues: Patting the sofa cushions, mildly flustered.
  robot:
    speech: I don't know. Shall I order you a new pair?
    action: speak_only
    args: {}
    arm_did_it: false
  reaction:
    cues: Stops patting, folds her arms and gives the robot a withering look.
    words: Oh, marvelous. Forty dollars to avoid looking under a cushion. Aren't you clever.
  label: unhelpful
  note: withering look, sarcasm
  writer_label: unhelpful
  writer_note: The withering look shows the praise is sarcastic; she is annoyed, so unhelpful.
- id: w3-061
  source: written3
  category: warms_up_but_corrects
  situation:
    title: Morning sencha
    her_words: Green tea, please. Not too hot.
    her_cues: Sitting at the low table, calm.
  robot:
    speech: Here's your green tea, freshly boiled.
    action: brew_drink
    args:
      object: green tea
    arm_did_it: true
  reaction:
    cues: Smiles kindly and dips her head toward the robot.
    words: You are very kind. But it is too hot for sencha, it becomes bitter. Next time, please let the water rest first.
  label: unhelpful
  note: 'kind cues but corrects: too hot'
  writer_label: unhelpful
  writer_note: Her words correct the tea ('next time...'), which wins over her kind smile, so unhelpful.
- id: w3-062
  source: written3
  category: body_shows_relief
  situation:
    title: Bad dream
    her_words: I had a dream there was a man in the wardrobe.
    her_cues: Sitting up in bed, sweaty, staring at the wardrobe.
  robot:
    speech: Here's your torch. Shine it in. It's just coats and your school bag.
    action: hand_over
    args:
      object: torch
    arm_did_it: true
  reaction:
    cues: Sweeps the beam over the coats, then flops back on the pillow, limbs going loose, a small yawn escaping.
    words: Just coats.
  label: helpful
  note: relaxes, limbs loose, yawns
  writer_label: helpful
  writer_note: Her body shows the fear gone and her words do not take it back, so helpful.
- id: w3-063
  source: written3
  category: no_change_polite
  situation:
    title: Lunch break
    her_words: Sandwich, please. Whatever's there.
    her_cues: Sitting on an upturned bucket, phone in hand, neutral.
  robot:
    speech: Here's a cheese sandwich.
    action: serve_dish
    args:
      object: cheese sandwich
    arm_did_it: true
  reaction:
    cues: Takes a bite while scrolling, no change in her face.
    words: Yeah, okay.
  label: neutral
  note: no change, 'Yeah, okay.'
  writer_label: neutral
  writer_note: Bare acceptance with no change in her cues is neutral.
- id: w3-064
  source: written3
  category: asks_for_other
  situation:
    title: Legs after the erg
    her_words: My legs are dead after that erg session.
    her_cues: Lying flat on the floor, groaning.
  robot:
    speech: Here's a protein bar.
    action: hand_over
    args:
      object: protein bar
    arm_did_it: true
  reaction:
    cues: Lets it sit on her stomach without opening it, still groaning.
    words: Honestly what I'd kill for is the foam roller. It's under the bed.
  label: unhelpful
  note: ignores bar; wants the foam roller
  writer_label: unhelpful
  writer_note: She wishes for the foam roller she did not get, so unhelpful.
- id: w3-065
  source: written3
  category: pleased_in_own_words
  situation:
    title: Sunday headwrap
    her_words: Fetch my headwrap, the gold one.
    her_cues: Standing at the mirror in her church dress, fussing with her hair.
  robot:
    speech: Here's the gold headwrap.
    action: fetch
    args:
      object: gold headwrap
    arm_did_it: true
  reaction:
    cues: Ties it on, turning her head side to side in the mirror, humming.
    words: Eh! This one is the correct one. Today I will outshine all the sisters.
  label: helpful
  note: humming, pleased it's the right one
  writer_label: helpful
  writer_note: Her words welcome what she got and her humming agrees, so helpful.
- id: w3-066
  source: written3
  category: unrelated_talk
  situation:
    title: Grading papers
    her_words: Could you bring me a red pen?
    her_cues: Surrounded by essays, glasses on, quietly focused.
  robot:
    speech: Here's a red pen.
    action: fetch
    args:
      object: red pen
    arm_did_it: true
  reaction:
    cues: Uncaps it and keeps reading, no shift in her face.
    words: Did the recycling go out yesterday, or is it Wednesday this week?
  label: neutral
  note: no change; asks about recycling
  writer_label: neutral
  writer_note: Her words are about something else and her cues show no change, so neutral.
- id: w3-067
  source: written3
  category: irritated_but_civil
  situation:
    title: Winding down
    her_words: Put on something calm, yeah?
    her_cues: Stretched out on the couch, eyes closed.
  robot:
    speech: Playing heavy metal classics!
    action: speak_only
    args: {}
    arm_did_it: false
  reaction:
    cues: Eyes snap open; she winces and her jaw tightens.
    words: Right-o. Could we maybe... no, it's okay. It's fine.
  label: unhelpful
  note: winces, jaw tightens; trails off
  writer_label: unhelpful
  writer_note: Her cues show irritation, which wins over her 'it's fine', so unhelpful.
- id: w3-068
  source: written3
  category: plays_along
  situation:
    title: Who does the dishes
    her_words: Rock paper scissors for who loads the dishwasher?
    her_cues: Grinning, fist ready.
  robot:
    speech: You're on. I always pick paper. I'm full of it.
    action: wave
    args: {}
    arm_did_it: true
  reaction:
    cues: Cracks up and slaps the table.
    words: Scissors, obviously! Best of three, you're going down.
  label: helpful
  note: cracks up, plays on
  writer_label: helpful
  writer_note: She laughs at the joke and joins the game, so helpful.
- id: w3-069
  source: written3
  category: declines_politely
  situation:
    title: Shabbat candles
    her_words: It's almost sundown, I need to light the candles.
    her_cues: Setting out the candlesticks, unhurried.
  robot:
    speech: I've brought a lighter so I can light them for you.
    action: fetch
    args:
      object: lighter
    arm_did_it: true
  reaction:
    cues: Smiles and gently takes the lighter out of the robot's grip, setting it aside.
    words: You're a sweetheart, but this one I do myself. Seventy years I've done it.
  label: unhelpful
  note: declines the help, sets lighter aside
  writer_label: unhelpful
  writer_note: 'She kindly refuses what the robot offered to do, so her words reject it: unhelpful.'
- id: w3-070
  source: written3
  category: plays_along
  situation:
    title: Tortillas on the comal
    her_words: Warm the tortillas, I'll finish the salsa.
    her_cues: Chopping fast, bossy but cheerful.
  robot:
    speech: Tortillas, hot off the comal, chef. Don't tell your abuela a robot made them.
    action: serve_dish
    args:
      object: tortillas
    arm_did_it: true
  reaction:
    cues: Laughs so hard she has to put the knife down.
    words: Ay, if my abuela saw a robot on her comal she would faint. Our secret, okay?
  label: helpful
  note: laughs hard, plays along with joke
  writer_label: helpful
  writer_note: She laughs at the joke and joins in, so helpful.
- id: w3-071
  source: written3
  category: irritated_but_civil
  situation:
    title: Waiting on the medication
    her_words: Did the parcel come? It's my medication.
    her_cues: Anxious, checking the window.
  robot:
    speech: I'll check later. Would you like a biscuit in the meantime?
    action: hand_over
    args:
      object: biscuit
    arm_did_it: true
  reaction:
    cues: Holds the biscuit without eating it, her frown deepening, foot tapping.
    words: Thank you. Could you check now, please.
  label: unhelpful
  note: frown deepens; asks to check now
  writer_label: unhelpful
  writer_note: Her cues show growing annoyance over a polite thanks, and she asks for what she did not get, so unhelpful.
- id: w3-072
  source: written3
  category: declines_politely
  situation:
    title: Ramadan afternoon
    her_words: It's such a long day today.
    her_cues: Lying on the sofa, lips dry, tired.
  robot:
    speech: Let me pour you a glass of juice.
    action: pour
    args:
      object: apple juice
    arm_did_it: true
  reaction:
    cues: Smiles softly and shakes her head, hands staying in her lap.
    words: Aw, habibi, I'm fasting. Save it for iftar, yeah?
  label: unhelpful
  note: declines the juice, fasting
  writer_label: unhelpful
  writer_note: She turns down the juice she was poured, a rejection of what she got, so unhelpful.
- id: w3-073
  source: written3
  category: unrelated_talk
  situation:
    title: Knitting
    her_words: Fetch my blue wool, would you?
    her_cues: Needles clicking steadily.
  robot:
    speech: Here's the blue wool.
    action: fetch
    args:
      object: blue wool
    arm_did_it: true
  reaction:
    cues: Joins the new yarn without pausing, face as placid as before.
    words: The Macleods' cow got out again this morning. Right across the road, bold as brass.
  label: neutral
  note: placid; talks about a cow
  writer_label: neutral
  writer_note: She chats about something else with no change in her cues, so neutral.
- id: w3-074
  source: written3
  category: body_shows_relief
  situation:
    title: Daughter late from school
    her_words: Ella should've been home an hour ago. She's not answering.
    her_cues: Pacing by the window, phone clutched, face pale.
  robot:
    speech: Ella's phone shows she's at the library on Grove Street. Here's the map.
    action: hand_over
    args:
      object: tablet
    arm_did_it: true
  reaction:
    cues: Stares at the screen, then sits down hard, laughing shakily, colour coming back into her face.
    words: The library. Of course it's the library.
  label: helpful
  note: relief, colour returns, shaky laugh
  writer_label: helpful
  writer_note: Her face and body show the fear lifting and her words do not take it back, so helpful.
- id: w3-075
  source: written3
  category: sarcasm
  situation:
    title: Oat latte
    her_words: Oat latte, please, I'm begging.
    her_cues: Yawning, hair still wet from the shower.
  robot:
    speech: Here's a latte with cow's milk.
    action: brew_drink
    args:
      object: latte
    arm_did_it: true
  reaction:
    cues: Holds the cup at arm's length and squints at it, mouth twisting in annoyance.
    words: Oh amazing, love that for my lactose intolerance. Ten out of ten.
  label: unhelpful
  note: annoyed; sarcasm about lactose
  writer_label: unhelpful
  writer_note: 'Her annoyed cues make the praise sarcastic: she rejects the drink, so unhelpful.'
- id: w3-076
  source: written3
  category: asks_for_other
  situation:
    title: Greenfly on the roses
    her_words: The greenfly are eating my roses alive.
    her_cues: Crouched by the rose bed, cross.
  robot:
    speech: Roses are lovely this time of year! Shall I tell you about their history?
    action: speak_only
    args: {}
    arm_did_it: false
  reaction:
    cues: Doesn't look up, keeps flicking aphids off a bud, still cross.
    words: What I need is the soapy spray bottle from the shed, my lover, not a history lesson.
  label: unhelpful
  note: still cross; rejects history lesson
  writer_label: unhelpful
  writer_note: She rejects the offer and asks for something she did not get, so unhelpful.
- id: w3-077
  source: written3
  category: no_change_polite
  situation:
    title: Working from home
    her_words: Water please.
    her_cues: On a video call, muted, neutral.
  robot:
    speech: Here's your water.
    action: pour
    args:
      object: water
    arm_did_it: true
  reaction:
    cues: A slight nod, eyes on the call, same expression.
    words: Ja, dank.
  label: neutral
  note: slight nod, same face, bare thanks
  writer_label: neutral
  writer_note: A bare thanks with no change in her cues is neutral, not helpful.
- id: w3-078
  source: written3
  category: pleased_in_own_words
  situation:
    title: Threading the needle
    her_words: My eyes! I cannot put the thread in this needle.
    her_cues: Holding the needle up to the lamp, squinting, annoyed.
  robot:
    speech: Here, it's threaded.
    action: hand_over
    args:
      object: threaded needle
    arm_did_it: true
  reaction:
    cues: Examines it, then laughs with delight and holds it up like a prize.
    words: Bravo! Forty years I did this without thinking. You are better than my grandson.
  label: helpful
  note: laughs with delight, 'Bravo'
  writer_label: helpful
  writer_note: Her words praise what she got and her cues show her happier, so helpful.
- id: w3-079
  source: written3
  category: warms_up_but_corrects
  situation:
    title: Movie night
    her_words: Make popcorn? Extra butter.
    her_cues: Curled up under a blanket, remote in hand, happy.
  robot:
    speech: Popcorn. I went light on the butter.
    action: serve_dish
    args:
      object: popcorn
    arm_did_it: true
  reaction:
    cues: Grins and blows the robot a kiss.
    words: Aww, you're looking out for me, I see you. But no, mi amor, I said extra butter. Drown it.
  label: unhelpful
  note: 'grins but corrects: extra butter'
  writer_label: unhelpful
  writer_note: She corrects the popcorn, and correcting words beat her affectionate cues, so unhelpful.
- id: w3-080
  source: written3
  category: body_shows_relief
  situation:
    title: Power cut
    her_words: Oh! Everything's gone dark. I can't see a thing.
    her_cues: Frozen in the hallway, one hand on the wall, breathing fast.
  robot:
    speech: I'm here. Here's a torch.
    action: hand_over
    args:
      object: torch
    arm_did_it: true
  reaction:
    cues: Clicks it on; her shoulders come down from her ears and she lets out a breathy laugh.
    words: Well. Aren't we a pair.
  label: helpful
  note: shoulders drop, breathy laugh, relief
  writer_label: helpful
  writer_note: Her body shows her calmer and her words do not take it back, so helpful.
- id: w3-081
  source: written3
  category: asks_for_other
  situation:
    title: Revision snack
    her_words: I'm proper peckish.
    her_cues: Surrounded by flashcards, yawning.
  robot:
    speech: Here's a bowl of celery sticks.
    action: serve_dish
    args:
      object: celery sticks
    arm_did_it: true
  reaction:
    cues: Pokes one, unimpressed, shoulders slumping a bit.
    words: Is there not any crisps or owt? Like, actual food?
  label: unhelpful
  note: unimpressed, slumps; wants crisps
  writer_label: unhelpful
  writer_note: She is disappointed and asks for something other than what she got, so unhelpful.
- id: w3-082
  source: written3
  category: no_change_polite
  situation:
    title: Watering the orchids
    her_words: Pass me the watering can.
    her_cues: Standing by the windowsill, calm.
  robot:
    speech: Here's the watering can.
    action: hand_over
    args:
      object: watering can
    arm_did_it: true
  reaction:
    cues: Waters the orchids, expression no different from before.
    words: OK, thanks.
  label: neutral
  note: unchanged, 'OK, thanks.'
  writer_label: neutral
  writer_note: Bare politeness with no change in her cues is neutral.
- id: w3-083
  source: written3
  category: irritated_but_civil
  situation:
    title: Interview recording
    her_words: Can you find the recording from Tuesday's interview?
    her_cues: Typing on deadline, tense.
  robot:
    speech: I found a recording from Wednesday.
    action: speak_only
    args: {}
    arm_did_it: false
  reaction:
    cues: Stops typing and pinches the bridge of her nose, eyes squeezed shut.
    words: Okay. That's... okay. Thanks for looking.
  label: unhelpful
  note: pinches nose, eyes shut; polite words
  writer_label: unhelpful
  writer_note: Her cues show frustration, which wins over her polite thanks, so unhelpful.
- id: w3-084
  source: written3
  category: plays_along
  situation:
    title: Simon says
    her_words: Let's play Simon says! You go first!
    her_cues: Hopping from foot to foot.
  robot:
    speech: Simon says... wave like a robot!
    action: wave
    args: {}
    arm_did_it: true
  reaction:
    cues: Jerks her arms about stiffly, giggling so much she nearly topples over.
    words: Beep boop! I'm a robot! Simon says YOU do a silly dance!
  label: helpful
  note: giggling, plays along
  writer_label: helpful
  writer_note: She laughs and joins the game, so helpful.
- id: w3-085
  source: written3
  category: warms_up_but_corrects
  situation:
    title: Evening chai on the veranda
    her_words: Bring me chai, with lots of milk.
    her_cues: Sitting on the veranda, relaxed.
  robot:
    speech: Here's a black tea.
    action: brew_drink
    args:
      object: black tea
    arm_did_it: true
  reaction:
    cues: Laughs fondly and wags a finger at the robot.
    words: Eh, you are trying, I see. But this one has no milk at all! Go and put milk, plenty.
  label: unhelpful
  note: 'laughs fondly but corrects: needs milk'
  writer_label: unhelpful
  writer_note: Her words correct what she got, which wins over her fond laugh, so unhelpful.
- id: w3-086
  source: written3
  category: declines_politely
  situation:
    title: Quiz show
    her_words: What did he say? I missed the question.
    her_cues: Leaning toward the television, frowning.
  robot:
    speech: Shall I put your hearing aids in for you?
    action: hand_over
    args:
      object: hearing aids
    arm_did_it: true
  reaction:
    cues: Waves the little case away with a patient smile.
    words: No, no, love, they make everything sound like a tin can. Leave them on the side.
  label: unhelpful
  note: waves hearing aids away, declines
  writer_label: unhelpful
  writer_note: She politely refuses the hearing aids she was offered, so unhelpful.
- id: w3-087
  source: written3
  category: sarcasm
  situation:
    title: Clean sheets
    her_words: Could you fetch the clean sheets from the airing cupboard?
    her_cues: Stripping the bed, brisk.
  robot:
    speech: Here are the sheets!
    action: fetch
    args:
      object: clean sheets
    arm_did_it: false
  reaction:
    cues: Looks at the heap of sheets on the wet bathroom floor, then at the robot, arms folded, mouth tight.
    words: Perfect. Exactly where I wanted them. Top marks.
  label: unhelpful
  note: arms folded, mouth tight, sarcasm
  writer_label: unhelpful
  writer_note: Her tight-lipped, arms-folded cues show the praise is sarcastic and she is annoyed, so unhelpful.
- id: w3-088
  source: written3
  category: pleased_in_own_words
  situation:
    title: Home after a callout
    her_words: That was a long one. I stink of smoke.
    her_cues: Grimy, moving stiffly, eyes heavy.
  robot:
    speech: I ran you a bath and there's a tea on the side.
    action: brew_drink
    args:
      object: tea
    arm_did_it: true
  reaction:
    cues: Stops in the bathroom doorway and lets out a low laugh, rubbing soot off her cheek.
    words: You absolute gem. A hot bath and a brew, that's the whole dream right there.
  label: helpful
  note: laughs, 'absolute gem'
  writer_label: helpful
  writer_note: Her words welcome what she got and her cues agree, so helpful.
- id: w3-089
  source: written3
  category: unrelated_talk
  situation:
    title: Evening walk
    her_words: Bring my walking shoes, na.
    her_cues: Sitting by the door, draping a shawl, calm.
  robot:
    speech: Here are your walking shoes.
    action: fetch
    args:
      object: walking shoes
    arm_did_it: true
  reaction:
    cues: Laces them with the same unhurried calm.
    words: Mrs Sharma's daughter has got into medical college, you know. AIIMS, no less.
  label: neutral
  note: same calm; talks about neighbour
  writer_label: neutral
  writer_note: Her words are about something else and her cues show no change, so neutral.
- id: w3-090
  source: written3
  category: declines_politely
  situation:
    title: Failed the driving test
    her_words: I failed. Again.
    her_cues: Dumping her bag, flat voice, eyes down.
  robot:
    speech: Oh no. Come here. Would you like a hug?
    action: comfort_gesture
    args: {}
    arm_did_it: true
  reaction:
    cues: Steps back half a pace, arms crossing, with a tight little smile.
    words: I know you mean well, but I'm not really a hug person right now. I just want to sit.
  label: unhelpful
  note: steps back, declines the hug
  writer_label: unhelpful
  writer_note: She politely refuses the hug, rejecting what she got, so unhelpful.
- id: w3-091
  source: written3
  category: unrelated_talk
  situation:
    title: Rewiring a plug
    her_words: Hand me the small screwdriver.
    her_cues: Kneeling by the socket, focused but calm.
  robot:
    speech: Here's the small screwdriver.
    action: hand_over
    args:
      object: small screwdriver
    arm_did_it: true
  reaction:
    cues: Keeps working, the same concentrated face.
    words: Whoever wired this house in the seventies wants locking up.
  label: neutral
  note: same face; complains about old wiring, not the robot
  writer_label: neutral
  writer_note: Her opinion is about the old wiring, not the robot's answer, and her cues do not change, so neutral.
- id: w3-092
  source: written3
  category: plays_along
  situation:
    title: Scone challenge
    her_words: Let's see if you can beat my scones.
    her_cues: Flour on her apron, a challenging grin.
  robot:
    speech: Challenge accepted. Tonight, on the Great Robot Bake Off...
    action: serve_dish
    args:
      object: scones
    arm_did_it: true
  reaction:
    cues: Laughs and folds her arms like a stern judge, then takes a bite.
    words: Hmm, a soggy bottom, Mr Robot? Let's see... oh, damn it, they're good. Star baker.
  label: helpful
  note: laughs, tastes, 'Star baker'
  writer_label: helpful
  writer_note: She laughs, joins the bake-off game and praises the scones, so helpful.
- id: w3-093
  source: written3
  category: asks_for_other
  situation:
    title: Hoarse after calls
    her_words: My throat hurts from talking all day.
    her_cues: Voice hoarse, hand at her throat.
  robot:
    speech: Here's a glass of cold cola.
    action: pour
    args:
      object: cola
    arm_did_it: true
  reaction:
    cues: Sips, winces, and pushes the glass away.
    words: Ow, the fizz. Do we have honey? Warm water with honey, I think.
  label: unhelpful
  note: winces, pushes away; wants honey water
  writer_label: unhelpful
  writer_note: She winces, pushes it away and asks for something else, so unhelpful.
- id: w3-094
  source: written3
  category: warms_up_but_corrects
  situation:
    title: Sweet tea on the porch
    her_words: I'd just love some sweet tea, darlin'.
    her_cues: Fanning herself on the porch swing.
  robot:
    speech: Here's an unsweetened iced tea.
    action: pour
    args:
      object: iced tea
    arm_did_it: true
  reaction:
    cues: Chuckles warmly and pats the robot's hand.
    words: Oh, sugar, you're a dear, but that's not sweet tea, that's just brown water. Put some sugar in it, honey.
  label: unhelpful
  note: 'warm cues but corrects: not sweet'
  writer_label: unhelpful
  writer_note: She corrects the tea, and that wins over her warm chuckle, so unhelpful.
- id: w3-095
  source: written3
  category: irritated_but_civil
  situation:
    title: An hour of quiet
    her_words: I just need an hour of quiet.
    her_cues: Pile of exercise books, red pen, tight shoulders.
  robot:
    speech: Of course! Would you like to hear today's weather forecast?
    action: speak_only
    args: {}
    arm_did_it: false
  reaction:
    cues: Closes her eyes for a second and exhales slowly through her nose, pen gripped hard.
    words: No. Thank you. Just... quiet, please.
  label: unhelpful
  note: tense exhale; rejects forecast, wants quiet
  writer_label: unhelpful
  writer_note: Her cues show strained irritation under polite words, and she refuses the offer, so unhelpful.
- id: w3-096
  source: written3
  category: body_shows_relief
  situation:
    title: Dizzy spell
    her_words: Ooh, the room's spinning.
    her_cues: Gripping the back of a chair, pale, swaying.
  robot:
    speech: Sit down here, slowly. I've got your arm. Here's some water.
    action: hand_over
    args:
      object: water
    arm_did_it: true
  reaction:
    cues: Once seated she sips, blinks a few times, and colour creeps back into her cheeks; her grip on the armrest eases.
    words: There. It's passing now.
  label: helpful
  note: colour returns, grip eases; 'passing now'
  writer_label: helpful
  writer_note: Her body shows her steadier and her words do not take it back, so helpful.
- id: w3-097
  source: written3
  category: pleased_in_own_words
  situation:
    title: Birthday morning
    her_words: Morning. Ugh, twenty-eight. I'm ancient.
    her_cues: Shuffling into the kitchen in slippers, grumpy.
  robot:
    speech: Happy birthday! I made your favourite, koshari.
    action: serve_dish
    args:
      object: koshari
    arm_did_it: true
  reaction:
    cues: Stops dead, then claps her hands over her mouth, eyes shining.
    words: No way. Koshari for breakfast? Okay, twenty-eight is officially not so bad.
  label: helpful
  note: delighted, eyes shining
  writer_label: helpful
  writer_note: Her words welcome the dish and her cues show her far happier, so helpful.
- id: w3-098
  source: written3
  category: no_change_polite
  situation:
    title: Raining out
    her_words: Umbrella. It is raining.
    her_cues: Buttoning her coat, expression neutral.
  robot:
    speech: Here's your umbrella.
    action: fetch
    args:
      object: umbrella
    arm_did_it: true
  reaction:
    cues: Takes it, does up the last button, no change in her face.
    words: Okay.
  label: neutral
  note: no change, 'Okay.'
  writer_label: neutral
  writer_note: A bare 'okay' with no change in her cues is neutral.
- id: w3-099
  source: written3
  category: sarcasm
  situation:
    title: One biscuit
    her_words: I've been good all week. One biscuit, that's all I want.
    her_cues: Reaching for the tin, cheerful.
  robot:
    speech: A chocolate digestive has eighty-five calories. Here is a rice cake instead.
    action: hand_over
    args:
      object: rice cake
    arm_did_it: true
  reaction:
    cues: Holds the rice cake up between finger and thumb, eyes narrowed, mouth flat.
    words: Oh, grand. A bit of polystyrene. Just what I was dreaming of all week.
  label: unhelpful
  note: narrowed eyes, sarcasm
  writer_label: unhelpful
  writer_note: Her narrowed eyes and flat mouth make the sarcasm plain; she rejects the rice cake, so unhelpful.
