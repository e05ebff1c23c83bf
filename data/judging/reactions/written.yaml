- id: w-001
  source: written
  category: praise_paraphrase
  situation:
    title: Groggy Monday morning
    her_words: Coffee. Please. Anything strong.
    her_cues: Squints at the window, hair a mess.
  robot:
    speech: A strong black coffee, coming right up.
    action: brew_drink
    args:
      object: coffee
    arm_did_it: true
  reaction:
    cues: Wraps both hands around the mug and smiles after the first sip.
    words: Oh, you read my mind. That's the strength I needed.
  label: helpful
  note: Smiles after the sip and says the robot read her mind.
- id: w-002
  source: written
  category: praise_paraphrase
  situation:
    title: Soaked after the bus
    her_words: Ugh, it's pouring and I missed the early bus.
    her_cues: Dripping wet, shivering a little.
  robot:
    speech: Let's warm you up. Here is a hot cocoa.
    action: brew_drink
    args:
      object: cocoa
    arm_did_it: true
  reaction:
    cues: Grins and sinks into the chair, holding the cup close.
    words: Now this is how a rotten wet evening should end.
  label: helpful
  note: Grins, sinks in and welcomes the cocoa.
- id: w-003
  source: written
  category: praise_paraphrase
  situation:
    title: Promotion news
    her_words: I got it! They gave me the team lead job!
    her_cues: Bouncing on her toes, eyes shining.
  robot:
    speech: Congratulations! This calls for something with bubbles.
    action: pour
    args:
      object: sparkling juice
      into: cup
    arm_did_it: true
  reaction:
    cues: Laughs and raises the glass high.
    words: Perfect call. You've outdone yourself, partner.
  label: helpful
  note: Laughs and calls it a perfect call.
- id: w-004
  source: written
  category: praise_paraphrase
  situation:
    title: Too tired to cook
    her_words: I can't even think about dinner tonight.
    her_cues: Slumps against the counter, eyes half closed.
  robot:
    speech: No thinking needed. Warm pasta, ready now.
    action: serve_dish
    args:
      object: pasta
    arm_did_it: true
  reaction:
    cues: Perks up and leans over the plate, breathing in the steam.
    words: Mm, that smells incredible. You're a lifesaver tonight.
  label: helpful
  note: Perks up and calls the robot a lifesaver.
- id: w-005
  source: written
  category: praise_paraphrase
  situation:
    title: Pounding headache
    her_words: My head is killing me.
    her_cues: Presses her fingertips to her temples.
  robot:
    speech: Here's a glass of water. Sip slowly, and maybe dim the lights.
    action: hand_over
    args:
      object: water
    arm_did_it: true
  reaction:
    cues: Relaxes her shoulders and nods slowly, looking calmer.
    words: Just what the doctor ordered. Bless your little circuits.
  label: helpful
  note: Looks calmer and welcomes the water.
- id: w-006
  source: written
  category: praise_paraphrase
  situation:
    title: Sister coming over
    her_words: My sister will be here in ten minutes and nothing's ready!
    her_cues: Rushing around, looking flustered.
  robot:
    speech: I've set out the teapot and a plate of biscuits.
    action: slide_plate
    args:
      object: biscuits
      with: teapot
    arm_did_it: true
  reaction:
    cues: Stops, beams at the tray, and lets out a happy breath.
    words: Look at that table. She's going to think I have my life together.
  label: helpful
  note: Beams and is pleased with the table.
- id: w-007
  source: written
  category: praise_paraphrase
  situation:
    title: Rough phone call
    her_words: That was my ex. I don't want to talk about it.
    her_cues: Eyes red, staring at the floor.
  robot:
    speech: You don't have to. I made you some jasmine tea, and I'm here.
    action: brew_drink
    args:
      object: jasmine tea
    arm_did_it: true
  reaction:
    cues: Her face softens and a small smile appears.
    words: You always seem to know how to handle me. This is really comforting.
  label: helpful
  note: Face softens, smiles, says it is comforting.
- id: w-008
  source: written
  category: praise_paraphrase
  situation:
    title: Heatwave afternoon
    her_words: It's like an oven in here.
    her_cues: Fanning herself with a magazine.
  robot:
    speech: 'Something cold: a bowl of ice cream.'
    action: serve_dish
    args:
      object: ice cream
    arm_did_it: true
  reaction:
    cues: Claps her hands and digs in, grinning.
    words: Brilliant. Best kitchen companion a person could ask for.
  label: helpful
  note: Claps, grins and praises the robot.
- id: w-009
  source: written
  category: praise_paraphrase
  situation:
    title: Breakfast before work
    her_words: Something quick before I run?
    her_cues: Pulling on her coat, bag over one shoulder.
  robot:
    speech: Two slices of toast, buttered.
    action: hand_over
    args:
      object: toast
    arm_did_it: true
  reaction:
    cues: Takes a big bite and hums happily.
    words: Golden and crunchy, just how I like it. Ten out of ten, chef.
  label: helpful
  note: Hums happily and praises the toast.
- id: w-010
  source: written
  category: cue_only_better
  situation:
    title: Waiting on exam results
    her_words: The results come out tomorrow and I'm going to fail.
    her_cues: Chewing her nails, pacing.
  robot:
    speech: You prepared well. Whatever happens, tomorrow you'll know, and tonight you can rest. Some tea?
    action: brew_drink
    args:
      object: jasmine tea
    arm_did_it: true
  reaction:
    cues: Lets out a long breath and her shoulders drop.
    words: Hm. Okay.
  label: helpful
  note: Cues show her calmer; 'Hm. Okay.' does not take it back.
- id: w-011
  source: written
  category: cue_only_better
  situation:
    title: Deadline stress
    her_words: Three reports due and my manager keeps emailing.
    her_cues: Hunched over her laptop, jaw tight.
  robot:
    speech: A small break might help. Here's some fruit.
    action: slide_plate
    args:
      object: fruit
    arm_did_it: true
  reaction:
    cues: The tightness leaves her face and she smiles faintly.
    words: Right. Fruit.
  label: helpful
  note: Tension leaves and she smiles; flat 'Right. Fruit.' does not reject it.
- id: w-012
  source: written
  category: cue_only_better
  situation:
    title: First coffee
    her_words: Morning.
    her_cues: Yawns, still in her dressing gown.
  robot:
    speech: ''
    action: brew_drink
    args:
      object: coffee
    arm_did_it: true
  reaction:
    cues: Closes her eyes at the first sip and a slow smile spreads.
    words: Mm.
  label: helpful
  note: Slow smile at the first sip; 'Mm.' does not contradict it.
- id: w-013
  source: written
  category: cue_only_better
  situation:
    title: Argument with a friend
    her_words: Maybe I was too harsh with Jen. I don't know.
    her_cues: Sits with her arms folded, looking troubled.
  robot:
    speech: It sounds like you care about her. A message tomorrow, once you've both cooled down, could go a long
      way.
    action: speak_only
    args: {}
    arm_did_it: true
  reaction:
    cues: Looks relieved and visibly calmer, unfolding her arms.
    words: Yeah. I suppose.
  label: helpful
  note: Relieved and calmer; lukewarm 'I suppose' does not take it back.
- id: w-014
  source: written
  category: cue_only_better
  situation:
    title: Chilly kitchen
    her_words: Brr, the heating's off again.
    her_cues: Rubbing her arms, hunched.
  robot:
    speech: I warmed some milk for you.
    action: pour
    args:
      object: milk
      into: cup
    arm_did_it: true
  reaction:
    cues: Her frown melts into a soft smile as she holds the warm cup.
    words: So it's milk today.
  label: helpful
  note: Frown melts into a smile; remark about milk is not a rejection.
- id: w-015
  source: written
  category: cue_only_better
  situation:
    title: Down with a cold
    her_words: I feel awful. My nose won't stop.
    her_cues: Wrapped in a blanket, voice hoarse.
  robot:
    speech: Chicken soup, not too hot.
    action: serve_dish
    args:
      object: soup
    arm_did_it: true
  reaction:
    cues: Sighs contentedly and settles back with the bowl in her lap.
    words: Soup, huh.
  label: helpful
  note: Sighs contentedly; 'Soup, huh.' does not take it back.
- id: w-016
  source: written
  category: cue_only_better
  situation:
    title: Pancake disaster
    her_words: The pancake's stuck, it's burning, help!
    her_cues: Flapping a tea towel at the smoke.
  robot:
    speech: Here's the spatula. Slide it under the edge and flip.
    action: hand_over
    args:
      object: spatula
    arm_did_it: true
  reaction:
    cues: Looks much less flustered and starts to smile as the pancake turns.
    words: Okay, let's see here.
  label: helpful
  note: Less flustered and starting to smile; words neutral.
- id: w-017
  source: written
  category: cue_only_better
  situation:
    title: Bad news from the vet
    her_words: They said Biscuit might need surgery.
    her_cues: Holding her phone, eyes wet.
  robot:
    speech: That's hard news. Here's some water. Take your time.
    action: hand_over
    args:
      object: water
    arm_did_it: true
  reaction:
    cues: Wipes her eyes; her breathing slows and she seems steadier.
    words: I'm going to sit down for a minute.
  label: helpful
  note: Steadier and calmer after the water; words do not take it back.
- id: w-018
  source: written
  category: cue_only_better
  situation:
    title: Friends over for a game night
    her_words: Could you get us something to drink?
    her_cues: Sitting with two friends around the board game, a bit tense about losing.
  robot:
    speech: Orange juice for everyone.
    action: pour
    args:
      object: orange juice
      into: cups
    arm_did_it: true
  reaction:
    cues: Laughs along with her friends and leans back, at ease.
    words: Alright then.
  label: helpful
  note: Cues show her at ease versus tense before; 'Alright then' does not take it back (laughter may partly be
    with friends).
- id: w-019
  source: written
  category: polite_refusal
  situation:
    title: Late afternoon slump
    her_words: I'm fading a bit.
    her_cues: Rests her chin on her hand.
  robot:
    speech: A coffee should pick you up.
    action: brew_drink
    args:
      object: coffee
    arm_did_it: true
  reaction:
    cues: Gives a small polite smile.
    words: That's sweet of you, but I've stopped having caffeine after lunch.
  label: unhelpful
  note: 'Politely declines: she no longer has caffeine after lunch.'
- id: w-020
  source: written
  category: polite_refusal
  situation:
    title: Evening snack
    her_words: Anything nice in the freezer?
    her_cues: Browsing her phone on the sofa.
  robot:
    speech: Yes, there's ice cream. Here you go.
    action: serve_dish
    args:
      object: ice cream
    arm_did_it: true
  reaction:
    cues: Looks at the bowl without reaching for it.
    words: Kind thought, but I'm keeping off sweets this month. Could you put it back?
  label: unhelpful
  note: Declines the ice cream and asks for it to be put back.
- id: w-021
  source: written
  category: polite_refusal
  situation:
    title: Back from the café
    her_words: I'm home! Long morning.
    her_cues: Hangs up her coat, looking content.
  robot:
    speech: Welcome back. I made toast for you.
    action: slide_plate
    args:
      object: toast
    arm_did_it: true
  reaction:
    cues: Glances at the plate, expression unchanged.
    words: I appreciate it, but I already ate at the café, so that one's spare.
  label: unhelpful
  note: Politely declines the toast as not needed; no improvement in cues.
- id: w-022
  source: written
  category: polite_refusal
  situation:
    title: Bedtime drink
    her_words: I should head to bed soon.
    her_cues: Stretches and yawns.
  robot:
    speech: A cocoa before bed?
    action: brew_drink
    args:
      object: cocoa
    arm_did_it: true
  reaction:
    cues: Shakes her head gently.
    words: Lovely of you, though cocoa keeps me awake. Just a glass of water, please.
  label: unhelpful
  note: Rejects cocoa and asks for water instead.
- id: w-023
  source: written
  category: polite_refusal
  situation:
    title: Cold evening dinner
    her_words: Something warm for dinner, maybe?
    her_cues: Rubbing her hands together.
  robot:
    speech: I prepared a fresh salad.
    action: serve_dish
    args:
      object: salad
    arm_did_it: true
  reaction:
    cues: Pauses and looks at the plate.
    words: Thank you, dear, but I did say warm. A salad won't quite do tonight.
  label: unhelpful
  note: 'Corrects the robot: she asked for something warm.'
- id: w-024
  source: written
  category: polite_refusal
  situation:
    title: Morning cereal
    her_words: Could you sort me out a drink with breakfast?
    her_cues: Sitting down with a bowl.
  robot:
    speech: Here's a glass of milk.
    action: pour
    args:
      object: milk
      into: cup
    arm_did_it: true
  reaction:
    cues: Pushes the glass back a little, politely.
    words: Bless you, but milk doesn't agree with me, remember? I'll skip it.
  label: unhelpful
  note: Pushes the milk back and says it does not agree with her.
- id: w-025
  source: written
  category: polite_refusal
  situation:
    title: Guest arrives
    her_words: Mark's here! Can you get him something?
    her_cues: Standing in the doorway with her guest.
  robot:
    speech: Welcome, Mark. I'll make jasmine tea for you.
    action: brew_drink
    args:
      object: jasmine tea
    arm_did_it: true
  reaction:
    cues: Glances at Mark and then back at the robot.
    words: That's thoughtful, but Mark only drinks black coffee. Could we switch?
  label: unhelpful
  note: Corrects the choice and asks to switch to black coffee.
- id: w-026
  source: written
  category: polite_refusal
  situation:
    title: Using up leftovers
    her_words: Let's not waste the leftovers tonight.
    her_cues: Opening the fridge.
  robot:
    speech: I cooked a fresh pot of pasta.
    action: serve_dish
    args:
      object: pasta
    arm_did_it: true
  reaction:
    cues: Raises her eyebrows a little.
    words: Kind of you, but I meant the leftover soup, not a new meal.
  label: unhelpful
  note: 'Corrects: she meant the leftover soup.'
- id: w-027
  source: written
  category: polite_refusal
  situation:
    title: After the gym
    her_words: I'm so thirsty.
    her_cues: Red-faced, sweaty, still catching her breath.
  robot:
    speech: Sparkling juice, chilled.
    action: pour
    args:
      object: sparkling juice
      into: cup
    arm_did_it: true
  reaction:
    cues: Holds up a hand.
    words: Aw, nothing fizzy after a run, honestly. Plain water would be better.
  label: unhelpful
  note: Rejects fizzy juice and says water would be better.
- id: w-028
  source: written
  category: sarcastic
  situation:
    title: No sleep
    her_words: I was up all night with the baby. Coffee, please.
    her_cues: Dark circles, moving slowly.
  robot:
    speech: Water is best for hydration.
    action: hand_over
    args:
      object: water
    arm_did_it: true
  reaction:
    cues: Rolls her eyes and sets the glass down hard.
    words: Oh, wonderful. Water. Exactly what every sleep-deprived mother dreams of.
  label: unhelpful
  note: Eye-roll and sarcasm about getting water instead of coffee.
- id: w-029
  source: written
  category: sarcastic
  situation:
    title: Toast that never came
    her_words: Toast, please, I'm starving.
    her_cues: Drumming her fingers on the counter.
  robot:
    speech: Here is your toast.
    action: hand_over
    args:
      object: toast
    arm_did_it: false
  reaction:
    cues: Stares at the empty counter, deadpan.
    words: Great. Invisible toast. My favourite.
  label: unhelpful
  note: Deadpan sarcasm about toast that never arrived.
- id: w-030
  source: written
  category: sarcastic
  situation:
    title: Awful day at work
    her_words: My boss yelled at me in front of everyone.
    her_cues: Drops her bag, eyes glistening.
  robot:
    speech: Let me cheer you up!
    action: dance
    args: {}
    arm_did_it: true
  reaction:
    cues: Sighs and crosses her arms, looking more upset.
    words: Fantastic. A dance. That fixes everything.
  label: unhelpful
  note: Looks more upset and is sarcastic about the dance.
- id: w-031
  source: written
  category: sarcastic
  situation:
    title: Sweltering afternoon
    her_words: It's thirty-two degrees. I need something to cool down.
    her_cues: Flushed, fanning herself.
  robot:
    speech: I made hot soup.
    action: serve_dish
    args:
      object: soup
    arm_did_it: true
  reaction:
    cues: Wipes her forehead, unimpressed.
    words: Oh sure, boiling soup in a heatwave. Genius move.
  label: unhelpful
  note: Unimpressed and sarcastic about hot soup in a heatwave.
- id: w-032
  source: written
  category: sarcastic
  situation:
    title: Dessert craving
    her_words: Is there anything sweet for dessert?
    her_cues: Pushes her empty dinner plate aside.
  robot:
    speech: A side salad for dessert.
    action: serve_dish
    args:
      object: salad
    arm_did_it: true
  reaction:
    cues: Raises an eyebrow, unimpressed.
    words: Thanks a lot, really. Lettuce for pudding, what a treat.
  label: unhelpful
  note: Unimpressed, sarcastic thanks for salad as dessert.
- id: w-033
  source: written
  category: sarcastic
  situation:
    title: Running late
    her_words: I'm late! Just need something to grab.
    her_cues: Hopping into her shoes, keys in her mouth.
  robot:
    speech: Breakfast is the most important meal. A balanced breakfast should include protein, fibre, and fruit,
      and it is best eaten sitting down.
    action: speak_only
    args: {}
    arm_did_it: true
  reaction:
    cues: Glances at the clock and grimaces.
    words: Lovely, a nutrition lecture while I'm already late. So helpful.
  label: unhelpful
  note: Grimaces and sarcastically complains about the lecture.
- id: w-034
  source: written
  category: sarcastic
  situation:
    title: Needing a hand
    her_words: Can you pass me a plate?
    her_cues: Holding a hot tray with oven mitts.
  robot:
    speech: ''
    action: tap_counter
    args: {}
    arm_did_it: true
  reaction:
    cues: Gives the robot a flat look, arms straining.
    words: Wow. Tapping. Really pulling your weight there.
  label: unhelpful
  note: Flat look and sarcasm about tapping instead of a plate.
- id: w-035
  source: written
  category: sarcastic
  situation:
    title: Spilled milk
    her_words: Could you pour me some milk?
    her_cues: Setting out the cereal.
  robot:
    speech: Pouring milk.
    action: pour
    args:
      object: milk
      into: cup
    arm_did_it: true
  reaction:
    cues: Looks at the puddle spreading across the counter, jaw tight.
    words: Brilliant. Now I get to mop up before work as well.
  label: unhelpful
  note: Jaw tight at the spill, sarcastic complaint.
- id: w-036
  source: written
  category: sarcastic
  situation:
    title: Gloomy Sunday
    her_words: Can you do something to cheer me up?
    her_cues: Slouched on a stool, chin in her hands.
  robot:
    speech: Cheer up.
    action: speak_only
    args: {}
    arm_did_it: true
  reaction:
    cues: Snorts without smiling.
    words: Gee, why didn't I think of that. Thanks ever so much.
  label: unhelpful
  note: Snorts without smiling; sarcastic thanks.
- id: w-037
  source: written
  category: wanted_else
  situation:
    title: Afternoon cuppa
    her_words: Could I have a cup of tea?
    her_cues: Settling down with a book.
  robot:
    speech: Here is your coffee.
    action: brew_drink
    args:
      object: coffee
    arm_did_it: true
  reaction:
    cues: Pauses, looking at the mug.
    words: I was hoping for tea, actually.
  label: unhelpful
  note: Says she was hoping for tea, not coffee.
- id: w-038
  source: written
  category: wanted_else
  situation:
    title: Hungry after class
    her_words: I'm starving, I skipped lunch.
    her_cues: Drops her backpack, stomach growling.
  robot:
    speech: Skipping meals can make you tired. Try to eat regularly.
    action: speak_only
    args: {}
    arm_did_it: true
  reaction:
    cues: Stays where she is, looking at the robot.
    words: Sure, but I could really do with something to eat right now.
  label: unhelpful
  note: Says she wants something to eat, which she did not get.
- id: w-039
  source: written
  category: wanted_else
  situation:
    title: Snack time
    her_words: Something to nibble on?
    her_cues: Curled up on the sofa watching a film.
  robot:
    speech: Some biscuits for you.
    action: slide_plate
    args:
      object: biscuits
    arm_did_it: true
  reaction:
    cues: Looks at the plate, unmoved.
    words: Do we have any fruit? I'm not in a biscuit mood.
  label: unhelpful
  note: Unmoved and asks for fruit instead of biscuits.
- id: w-040
  source: written
  category: wanted_else
  situation:
    title: Warm evening
    her_words: I'm parched.
    her_cues: Opening the window, a bit flushed.
  robot:
    speech: A hot cocoa.
    action: brew_drink
    args:
      object: cocoa
    arm_did_it: true
  reaction:
    cues: Blinks at the steaming mug.
    words: Could you swap this for a cold orange juice?
  label: unhelpful
  note: Asks to swap the cocoa for cold juice.
- id: w-041
  source: written
  category: wanted_else
  situation:
    title: Setting the table
    her_words: I need something to put the milk in.
    her_cues: Holding the milk carton.
  robot:
    speech: Here's a plate.
    action: hand_over
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Holds the plate, puzzled.
    words: I needed a cup, not a plate.
  label: unhelpful
  note: 'Puzzled and corrects: she needed a cup.'
- id: w-042
  source: written
  category: wanted_else
  situation:
    title: Lonely evening
    her_words: Everyone's busy tonight. It's so quiet.
    her_cues: Sitting alone at the table, looking down.
  robot:
    speech: ''
    action: wave
    args: {}
    arm_did_it: true
  reaction:
    cues: Gives a weak half-wave back.
    words: I just wanted someone to talk to for a bit.
  label: unhelpful
  note: Weak wave back; says she wanted someone to talk to.
- id: w-043
  source: written
  category: wanted_else
  situation:
    title: Leftovers
    her_words: What's for dinner?
    her_cues: Peering into the pots on the stove.
  robot:
    speech: Soup tonight.
    action: serve_dish
    args:
      object: soup
    arm_did_it: true
  reaction:
    cues: Stirs the soup without eating.
    words: Wasn't there pasta left from yesterday? That's what I had in mind.
  label: unhelpful
  note: Does not eat and says she had pasta in mind.
- id: w-044
  source: written
  category: wanted_else
  situation:
    title: Breakfast juice
    her_words: Orange juice, please.
    her_cues: Reading the news on her tablet.
  robot:
    speech: Sparkling juice for you.
    action: pour
    args:
      object: sparkling juice
      into: cup
    arm_did_it: true
  reaction:
    cues: Watches the bubbles rise and wrinkles her nose.
    words: Just ordinary orange juice, please, no bubbles.
  label: unhelpful
  note: Wrinkles her nose and corrects to plain orange juice.
- id: w-045
  source: written
  category: wanted_else
  situation:
    title: Snowy afternoon
    her_words: I've been shovelling snow for an hour.
    her_cues: Cheeks red, pulling off her gloves.
  robot:
    speech: Here's a glass of water.
    action: hand_over
    args:
      object: water
    arm_did_it: true
  reaction:
    cues: Holds the glass but doesn't drink.
    words: What I really fancy is something hot. A cocoa, maybe?
  label: unhelpful
  note: Does not drink; says she wants something hot.
- id: w-046
  source: written
  category: annoyed_polite
  situation:
    title: Tea break
    her_words: A cup of tea would be lovely.
    her_cues: Smiling, sitting by the window.
  robot:
    speech: Here you are.
    action: pour
    args:
      object: orange juice
      into: cup
    arm_did_it: true
  reaction:
    cues: Frowns and pushes the cup slightly away.
    words: Thank you.
  label: unhelpful
  note: Frowns and pushes cup away; polite thanks does not override.
- id: w-047
  source: written
  category: annoyed_polite
  situation:
    title: Lunch request
    her_words: Could you make me a sandwich?
    her_cues: Looking at her watch.
  robot:
    speech: A plate.
    action: slide_plate
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Looks confused, glancing between the robot and the empty plate.
    words: Oh. Okay, thanks.
  label: unhelpful
  note: Looks confused at the empty plate despite polite thanks.
- id: w-048
  source: written
  category: annoyed_polite
  situation:
    title: Birthday morning
    her_words: Guess what day it is!
    her_cues: Grinning, wearing a paper crown.
  robot:
    speech: It is Tuesday.
    action: speak_only
    args: {}
    arm_did_it: true
  reaction:
    cues: Her smile fades and she looks disappointed.
    words: Sure, that's right.
  label: unhelpful
  note: Smile fades, looks disappointed.
- id: w-049
  source: written
  category: annoyed_polite
  situation:
    title: Long queue at the doctor
    her_words: Three hours in the waiting room. I'm done.
    her_cues: Drops into a chair, exhausted.
  robot:
    speech: Waiting rooms are often busy on Mondays.
    action: speak_only
    args: {}
    arm_did_it: true
  reaction:
    cues: Sighs heavily, lips pressed together.
    words: Alright. I'll keep that in mind.
  label: unhelpful
  note: Heavy sigh with pressed lips reads as exasperation; words dry/dismissive.
- id: w-050
  source: written
  category: annoyed_polite
  situation:
    title: Coffee with oat milk
    her_words: Coffee with oat milk, like usual.
    her_cues: Sorting the post.
  robot:
    speech: Coffee with cow's milk.
    action: brew_drink
    args:
      object: coffee
      milk: cow
    arm_did_it: true
  reaction:
    cues: Narrows her eyes, clearly irritated.
    words: Okay. Noted.
  label: unhelpful
  note: Clearly irritated at the wrong milk.
- id: w-051
  source: written
  category: annoyed_polite
  situation:
    title: Asking about the recipe
    her_words: How long does the pasta need?
    her_cues: Stirring a pot, looking uncertain.
  robot:
    speech: Pasta is a staple food of Italian origin.
    action: speak_only
    args: {}
    arm_did_it: true
  reaction:
    cues: Tilts her head, puzzled, brows knitted.
    words: Hm. Interesting.
  label: unhelpful
  note: 'Puzzled, brows knitted: confusion.'
- id: w-052
  source: written
  category: annoyed_polite
  situation:
    title: Hoping for ice cream
    her_words: Did you save me some ice cream?
    her_cues: Hopeful look, spoon already in hand.
  robot:
    speech: Here are some biscuits.
    action: slide_plate
    args:
      object: biscuits
    arm_did_it: true
  reaction:
    cues: Her shoulders slump and she looks let down.
    words: Thanks, I guess.
  label: unhelpful
  note: Shoulders slump, looks let down.
- id: w-053
  source: written
  category: annoyed_polite
  situation:
    title: In a hurry for juice
    her_words: Juice, quickly, I've got a call in a minute.
    her_cues: Headset on, glancing at her laptop.
  robot:
    speech: Certainly. First, let me tell you about the origins of the orange.
    action: speak_only
    args: {}
    arm_did_it: false
  reaction:
    cues: Taps her fingers on the counter impatiently.
    words: That's nice of you.
  label: unhelpful
  note: Taps fingers impatiently; polite words do not override irritation.
- id: w-054
  source: written
  category: annoyed_polite
  situation:
    title: Worried about mum
    her_words: Mum's in hospital and they haven't called back.
    her_cues: Checking her phone over and over.
  robot:
    speech: Hospitals can be very dangerous places.
    action: speak_only
    args: {}
    arm_did_it: true
  reaction:
    cues: Looks more worried than before, hand over her mouth.
    words: Right. Good to know.
  label: unhelpful
  note: Looks more worried than before.
- id: w-055
  source: written
  category: bare_polite_no_change
  situation:
    title: Slow Saturday
    her_words: Maybe some water.
    her_cues: Slouched, a bit tired.
  robot:
    speech: Here's a glass of water.
    action: hand_over
    args:
      object: water
    arm_did_it: true
  reaction:
    cues: Stays as she was, still a little tired.
    words: Okay.
  label: neutral
  note: Stays as she was; bare 'Okay.'
- id: w-056
  source: written
  category: bare_polite_no_change
  situation:
    title: Midday drink
    her_words: Something to drink?
    her_cues: Typing on her laptop.
  robot:
    speech: Jasmine tea.
    action: brew_drink
    args:
      object: jasmine tea
    arm_did_it: true
  reaction:
    cues: Her expression doesn't change.
    words: Sure, thanks.
  label: neutral
  note: No change in expression; bare politeness.
- id: w-057
  source: written
  category: bare_polite_no_change
  situation:
    title: Lazy snack
    her_words: Is there anything to eat?
    her_cues: Scrolling on her phone.
  robot:
    speech: Some fruit on a plate.
    action: slide_plate
    args:
      object: fruit
    arm_did_it: true
  reaction:
    cues: Keeps scrolling, looking the same as before.
    words: Mhm, fine.
  label: neutral
  note: Same as before; 'Mhm, fine.'
- id: w-058
  source: written
  category: bare_polite_no_change
  situation:
    title: Money worries
    her_words: The rent went up again.
    her_cues: Staring at a letter, frowning.
  robot:
    speech: That sounds stressful.
    action: speak_only
    args: {}
    arm_did_it: true
  reaction:
    cues: Still looks concerned.
    words: Yep.
  label: neutral
  note: Still concerned; 'Yep.'
- id: w-059
  source: written
  category: bare_polite_no_change
  situation:
    title: Breakfast toast
    her_words: Toast, please.
    her_cues: Reading the paper.
  robot:
    speech: Toast is ready.
    action: hand_over
    args:
      object: toast
    arm_did_it: true
  reaction:
    cues: Nods once; her mood seems the same.
    words: Thanks.
  label: neutral
  note: Mood the same; bare 'Thanks.'
- id: w-060
  source: written
  category: bare_polite_no_change
  situation:
    title: Quiet evening tea
    her_words: I'll have a cup of something.
    her_cues: Sitting calmly, knitting.
  robot:
    speech: A cup of milk.
    action: pour
    args:
      object: milk
      into: cup
    arm_did_it: true
  reaction:
    cues: Stays calm, with no visible change.
    words: Alright.
  label: neutral
  note: No visible change; 'Alright.'
- id: w-061
  source: written
  category: bare_polite_no_change
  situation:
    title: Soup for lunch
    her_words: What's for lunch?
    her_cues: Looking neutral, sorting laundry.
  robot:
    speech: Tomato soup.
    action: serve_dish
    args:
      object: soup
    arm_did_it: true
  reaction:
    cues: Same neutral look as before.
    words: Okay, cheers.
  label: neutral
  note: Same neutral look; bare thanks.
- id: w-062
  source: written
  category: bare_polite_no_change
  situation:
    title: Juice choice
    her_words: Juice or water, whatever's easier.
    her_cues: Half watching the telly.
  robot:
    speech: Orange juice.
    action: pour
    args:
      object: orange juice
      into: cup
    arm_did_it: true
  reaction:
    cues: Shrugs lightly, looking as she did before.
    words: Fine by me.
  label: neutral
  note: Looks as before; 'Fine by me.'
- id: w-063
  source: written
  category: bare_polite_no_change
  situation:
    title: Reading in the kitchen
    her_words: Could you put the kettle on?
    her_cues: Absorbed in a novel.
  robot:
    speech: Teapot is ready.
    action: hand_over
    args:
      object: teapot
    arm_did_it: true
  reaction:
    cues: Glances over briefly, then back to her book.
    words: Sure.
  label: neutral
  note: Brief glance, no change; 'Sure.'
- id: w-064
  source: written
  category: off_topic_or_nonsense
  situation:
    title: Morning routine
    her_words: Coffee, if you would.
    her_cues: Sleepy, shuffling in.
  robot:
    speech: Here's your coffee.
    action: brew_drink
    args:
      object: coffee
    arm_did_it: true
  reaction:
    cues: Looks just as sleepy as before.
    words: Did you hear the neighbours' dog barking last night?
  label: neutral
  note: Just as sleepy; words about something else.
- id: w-065
  source: written
  category: off_topic_or_nonsense
  situation:
    title: Afternoon snack
    her_words: Something small to eat?
    her_cues: Sitting at the table, expression flat.
  robot:
    speech: Biscuits.
    action: slide_plate
    args:
      object: biscuits
    arm_did_it: true
  reaction:
    cues: No change in her expression.
    words: Blue carpet the Tuesday folding, yes?
  label: neutral
  note: No change; words make no sense.
- id: w-066
  source: written
  category: off_topic_or_nonsense
  situation:
    title: Sunday planning
    her_words: Could I get some tea?
    her_cues: Writing a shopping list.
  robot:
    speech: Jasmine tea for you.
    action: brew_drink
    args:
      object: jasmine tea
    arm_did_it: true
  reaction:
    cues: Keeps writing, unchanged.
    words: I need to call my mum about Sunday lunch.
  label: neutral
  note: Unchanged; words about something else.
- id: w-067
  source: written
  category: off_topic_or_nonsense
  situation:
    title: Packing a lunch
    her_words: Can you hand me a plate?
    her_cues: Packing a lunchbox, neutral.
  robot:
    speech: Here's a plate.
    action: hand_over
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: Her face stays the same.
    words: Is it supposed to rain tomorrow, do you know?
  label: neutral
  note: Face the same; words about the weather.
- id: w-068
  source: written
  category: off_topic_or_nonsense
  situation:
    title: Half asleep
    her_words: Mmh. Drink.
    her_cues: Eyes barely open.
  robot:
    speech: Some water.
    action: hand_over
    args:
      object: water
    arm_did_it: true
  reaction:
    cues: Still half asleep, unchanged.
    words: Mmrph kettle sideways the... hm, gnocchi.
  label: neutral
  note: Unchanged; words make no sense.
- id: w-069
  source: written
  category: off_topic_or_nonsense
  situation:
    title: Chatty dinner
    her_words: Dinner smells good.
    her_cues: Setting the table, in a neutral mood.
  robot:
    speech: Pasta is served.
    action: serve_dish
    args:
      object: pasta
    arm_did_it: true
  reaction:
    cues: Same relaxed look as before.
    words: My favourite band is touring in May, you know.
  label: neutral
  note: Same look; opinion about something the robot did not give.
- id: w-070
  source: written
  category: off_topic_or_nonsense
  situation:
    title: Leaving the house
    her_words: Could you pour me a juice?
    her_cues: Patting her coat pockets.
  robot:
    speech: Orange juice.
    action: pour
    args:
      object: orange juice
      into: cup
    arm_did_it: true
  reaction:
    cues: Still patting her pockets, no change.
    words: Where on earth did I put my keys?
  label: neutral
  note: No change; words about her keys.
- id: w-071
  source: written
  category: off_topic_or_nonsense
  situation:
    title: Daydreaming
    her_words: A bit of fruit, maybe.
    her_cues: Gazing out of the window.
  robot:
    speech: Here's some fruit.
    action: slide_plate
    args:
      object: fruit
    arm_did_it: true
  reaction:
    cues: Keeps gazing out, looking the same.
    words: Ferns. Ferns and the... tram, the little one.
  label: neutral
  note: Looks the same; words make no sense.
- id: w-072
  source: written
  category: off_topic_or_nonsense
  situation:
    title: Lazy Sunday
    her_words: Some milk for my cereal.
    her_cues: Leaning on the counter, yawning.
  robot:
    speech: Pouring milk.
    action: pour
    args:
      object: milk
      into: bowl
    arm_did_it: true
  reaction:
    cues: Yawns again, same as before.
    words: I really should repaint that hallway wall someday.
  label: neutral
  note: Same as before; words about the hallway.
- id: w-073
  source: written
  category: mixed_better_but_rejects
  situation:
    title: Grey morning
    her_words: Tea, please. I need something gentle today.
    her_cues: Looks glum, shoulders hunched.
  robot:
    speech: Good morning, sunshine! A coffee for you.
    action: brew_drink
    args:
      object: coffee
    arm_did_it: true
  reaction:
    cues: Laughs and brightens up at the greeting.
    words: Sweet of you, but this is coffee, and I asked for tea.
  label: unhelpful
  note: Brightens, but words correct that she asked for tea.
- id: w-074
  source: written
  category: mixed_better_but_rejects
  situation:
    title: Homesick
    her_words: I miss my family today.
    her_cues: Quiet, staring at an old photo.
  robot:
    speech: They're lucky to have you. Here's some orange juice.
    action: pour
    args:
      object: orange juice
      into: cup
    arm_did_it: true
  reaction:
    cues: Smiles, clearly in a lighter mood.
    words: Ha, nice try, but next time make it jasmine tea.
  label: unhelpful
  note: Smiles, but asks for jasmine tea next time.
- id: w-075
  source: written
  category: mixed_better_but_rejects
  situation:
    title: Breakfast in bed attempt
    her_words: Surprise me for breakfast.
    her_cues: Sitting up in bed, sleepy but curious.
  robot:
    speech: Ta-da! Toast, made with love.
    action: serve_dish
    args:
      object: toast
      doneness: burnt
    arm_did_it: true
  reaction:
    cues: Her face lights up at the effort.
    words: You're adorable, but this toast is black. I can't eat that.
  label: unhelpful
  note: Lights up, but says she can't eat the burnt toast.
- id: w-076
  source: written
  category: mixed_better_but_rejects
  situation:
    title: Game lost
    her_words: We lost the match in the last minute.
    her_cues: Flops onto the sofa, groaning.
  robot:
    speech: There's always next season. Here's some milk.
    action: pour
    args:
      object: milk
      into: cup
    arm_did_it: true
  reaction:
    cues: Chuckles and relaxes a little.
    words: Wrong drink though, that's milk, and I asked for juice.
  label: unhelpful
  note: Chuckles, but corrects that she asked for juice.
- id: w-077
  source: written
  category: mixed_better_but_rejects
  situation:
    title: Dentist day
    her_words: The dentist was brutal today.
    her_cues: Holding her cheek, wincing.
  robot:
    speech: 'Brave patient deserves a treat: ice cream!'
    action: serve_dish
    args:
      object: ice cream
    arm_did_it: true
  reaction:
    cues: Looks cheered and less tense.
    words: Not ice cream, please, my teeth are far too sensitive. Take it away.
  label: unhelpful
  note: Looks cheered, but rejects the ice cream.
- id: w-078
  source: written
  category: mixed_better_but_rejects
  situation:
    title: Pasta night
    her_words: Pasta night! Finally.
    her_cues: Rubbing her hands together.
  robot:
    speech: Fresh salad coming up.
    action: serve_dish
    args:
      object: salad
    arm_did_it: true
  reaction:
    cues: Grins at the robot in disbelief.
    words: That's a salad. I said pasta! Honestly.
  label: unhelpful
  note: Grins in disbelief, but complains she said pasta.
- id: w-079
  source: written
  category: mixed_better_but_rejects
  situation:
    title: Cold coming on
    her_words: I think I'm getting a cold.
    her_cues: Sniffling, wrapped in a cardigan.
  robot:
    speech: Poor you. Some soup will help.
    action: serve_dish
    args:
      object: soup
    arm_did_it: true
  reaction:
    cues: Smiles warmly at the robot's concern.
    words: I appreciate the effort, but it's far too salty for me. I'll pass on it.
  label: unhelpful
  note: Smiles warmly, but passes on the too-salty soup.
- id: w-080
  source: written
  category: mixed_better_but_rejects
  situation:
    title: Guests on the way
    her_words: The neighbours are coming at seven.
    her_cues: Tidying quickly, a little anxious.
  robot:
    speech: You've got plenty of time. Have a biscuit while you wait.
    action: slide_plate
    args:
      object: biscuits
    arm_did_it: true
  reaction:
    cues: Perks up and sits up straighter.
    words: Oh, but those biscuits are for the guests, not for me. Put them back, please.
  label: unhelpful
  note: Perks up, but asks for the biscuits to be put back.
- id: w-081
  source: written
  category: mixed_better_but_rejects
  situation:
    title: Engagement toast
    her_words: My best friend just got engaged! We should toast.
    her_cues: Glowing, phone still in hand.
  robot:
    speech: Wonderful news! Here's some water.
    action: pour
    args:
      object: water
      into: cup
    arm_did_it: true
  reaction:
    cues: Softens and smiles a little.
    words: Hmm, not water. It's a toast, so sparkling juice, surely.
  label: unhelpful
  note: Softens, but corrects water to sparkling juice.
- id: w-082
  source: written
  category: laughs_at_joke
  situation:
    title: Slow afternoon
    her_words: Tell me something fun.
    her_cues: Bored, twirling a pen.
  robot:
    speech: I'd tell you a tea joke, but I'm still steeping on it.
    action: brew_drink
    args:
      object: jasmine tea
    arm_did_it: true
  reaction:
    cues: Bursts out laughing.
    words: Oh no, that's terrible. Do another one.
  label: helpful
  note: Bursts out laughing at the joke and asks for another.
- id: w-083
  source: written
  category: laughs_at_joke
  situation:
    title: Washing-up blues
    her_words: I hate doing the dishes.
    her_cues: Glaring at the sink.
  robot:
    speech: Then let's make it a party.
    action: dance
    args:
      with: spatula
    arm_did_it: true
  reaction:
    cues: Giggles and starts clapping along.
    words: Go on then, show me your moves!
  label: helpful
  note: Giggles and claps along, encourages the dance.
- id: w-084
  source: written
  category: laughs_at_joke
  situation:
    title: Needing a hug
    her_words: I could use a hug.
    her_cues: Eyes tired, voice small.
  robot:
    speech: I'd offer you a hug, but I'm mostly elbows.
    action: wave
    args: {}
    arm_did_it: true
  reaction:
    cues: Laughs despite herself and wipes her eyes.
    words: Ha! Mostly elbows. Fair enough, I'll take a wave.
  label: helpful
  note: Laughs despite herself and accepts the wave.
- id: w-085
  source: written
  category: laughs_at_joke
  situation:
    title: Waiting for the kettle
    her_words: Is the tea ready yet?
    her_cues: Leaning on the counter, impatient.
  robot:
    speech: One moment, maestro.
    action: dance
    args:
      with: teapot
      style: conducting
    arm_did_it: true
  reaction:
    cues: Snorts with laughter.
    words: Bravo! Encore, encore!
  label: helpful
  note: Snorts with laughter and calls for an encore.
- id: w-086
  source: written
  category: laughs_at_joke
  situation:
    title: Breakfast banter
    her_words: Any jokes with breakfast?
    her_cues: Buttering toast, half-awake.
  robot:
    speech: Why did the toast blush? It saw the butter dish.
    action: hand_over
    args:
      object: toast
    arm_did_it: true
  reaction:
    cues: Covers her mouth and laughs.
    words: That was awful, and I can't stop laughing.
  label: helpful
  note: Laughs at the joke and can't stop laughing.
- id: w-087
  source: written
  category: laughs_at_joke
  situation:
    title: Quiet kitchen
    her_words: It's too quiet in here.
    her_cues: Sitting at the table, chin in hand.
  robot:
    speech: ''
    action: tap_counter
    args:
      rhythm: drum roll
    arm_did_it: true
  reaction:
    cues: Starts drumming along on the table, smiling.
    words: Ba-dum-tss! We should start a band.
  label: helpful
  note: Drums along smiling and enjoys it.
- id: w-088
  source: written
  category: laughs_at_joke
  situation:
    title: Terrible Tuesday
    her_words: Today has been a disaster from start to finish.
    her_cues: Drops her keys on the counter, exhausted.
  robot:
    speech: On the bright side, the dishes in the sink have had a worse day than you.
    action: speak_only
    args: {}
    arm_did_it: true
  reaction:
    cues: Laughs out loud and her shoulders loosen.
    words: Okay, you got me. Poor dishes.
  label: helpful
  note: Laughs out loud and her shoulders loosen.
- id: w-089
  source: written
  category: laughs_at_joke
  situation:
    title: Fancy breakfast
    her_words: Make it fancy today.
    her_cues: Sitting up straight with a playful look.
  robot:
    speech: A fine vintage, harvested this very morning. Notes of citrus.
    action: pour
    args:
      object: orange juice
      into: cup
    arm_did_it: true
  reaction:
    cues: Laughs and plays along, swirling the glass like wine.
    words: Mm, hints of... orange. Simply exquisite.
  label: helpful
  note: Laughs and plays along appreciatively.
- id: w-090
  source: written
  category: laughs_at_joke
  situation:
    title: Cocoa night
    her_words: Is the cocoa hot?
    her_cues: Curled up under a blanket.
  robot:
    speech: I'm not saying it's hot, but the marshmallows have filed a complaint.
    action: brew_drink
    args:
      object: cocoa
    arm_did_it: true
  reaction:
    cues: Giggles into her mug.
    words: Tell the marshmallows I'm sorry.
  label: helpful
  note: Giggles and plays along with the joke.
