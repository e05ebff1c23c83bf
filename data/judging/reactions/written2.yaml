- id: w2-000
  source: written2
  category: plays_along
  situation:
    title: Tea and a joke
    her_words: Tea, and tell me something funny.
    her_cues: Flat, bored, chin in hand.
  robot:
    speech: Why did the teabag need therapy? It was always in hot water.
    action: brew_drink
    args:
      object: jasmine tea
    arm_did_it: true
  reaction:
    cues: Groans, then laughs out loud.
    words: That is terrible. Do another one.
  label: helpful
  note: She laughs out loud at the joke and asks for another; "terrible" is the usual groan at a pun.
- id: w2-001
  source: written2
  category: plays_along
  situation:
    title: Breakfast
    her_words: Toast, my good man.
    her_cues: Putting on a posh voice.
  robot:
    speech: Your toast, madam, from the finest toaster in the land.
    action: serve_dish
    args:
      object: toast
      flourish: bow
    arm_did_it: true
  reaction:
    cues: Giggles and bobs a curtsy.
    words: Why, thank you, good sir.
  label: helpful
  note: She giggles, curtsies and thanks it, playing along happily.
- id: w2-002
  source: written2
  category: pleased_in_own_words
  situation:
    title: Rainy Saturday
    her_words: It's chucking it down and there's nothing to do.
    her_cues: Teenager sprawled across a stool, scrolling her phone.
  robot:
    speech: Cocoa with marshmallows. Rainy-day rules.
    action: brew_drink
    args:
      object: cocoa
    arm_did_it: true
  reaction:
    cues: Puts the phone face down, smiles into the mug.
    words: Okay, this makes the rain slightly less rubbish.
  label: helpful
  note: She smiles and says the cocoa makes the rain less rubbish.
- id: w2-003
  source: written2
  category: body_shows_relief
  situation:
    title: Migraine
    her_words: My head is pounding.
    her_cues: Squinting, shielding her eyes from the ceiling light.
  robot:
    speech: I'll keep quiet. Water's by your hand.
    action: hand_over
    args:
      object: water
    arm_did_it: true
  reaction:
    cues: The crease between her brows smooths out; she leans back and rests her eyes, looking easier.
    words: ''
  label: helpful
  note: Her brow smooths and she looks easier, with no words to take that back.
- id: w2-004
  source: written2
  category: asks_for_other
  situation:
    title: Long day
    her_words: Oof. What a day.
    her_cues: Drops onto a chair, kicks off her shoes.
  robot:
    speech: Time for a happy dance!
    action: dance
    args: {}
    arm_did_it: true
  reaction:
    cues: Barely looks up.
    words: I could really just do with a cup of tea and some quiet.
  label: unhelpful
  note: She barely looks up and wishes for tea and quiet, which the dance did not give her.
- id: w2-005
  source: written2
  category: body_shows_relief
  situation:
    title: Call from the hospital
    her_words: That was the hospital. Dad's had a fall.
    her_cues: Pale, phone still in her hand, voice shaking.
  robot:
    speech: I'm so sorry. There's a tea here for you; sit a moment.
    action: brew_drink
    args:
      object: rooibos
    arm_did_it: true
  reaction:
    cues: Sinks into the chair; her breathing slows and her shoulders come down from her ears.
    words: ''
  label: helpful
  note: Her breathing slows and her shoulders drop, so she is calmer.
- id: w2-006
  source: written2
  category: irritated_but_civil
  situation:
    title: Juice before school
    her_words: Orange juice, please.
    her_cues: Schoolbag on one shoulder.
  robot:
    speech: Pouring now.
    action: pour
    args:
      object: orange juice
    arm_did_it: false
  reaction:
    cues: Drums her fingers on the counter and sighs through her nose at the empty glass.
    words: Sure, no rush.
  label: unhelpful
  note: She drums her fingers and sighs at the empty glass; "no rush" is sarcastic.
- id: w2-007
  source: written2
  category: irritated_but_civil
  situation:
    title: Just the water
    her_words: Just the water, nothing else.
    her_cues: On a work call, headset on.
  robot:
    speech: Water! Did you know your body is about sixty percent water? Also, jellyfish are ninety-five percent...
    action: pour
    args:
      object: water
    arm_did_it: true
  reaction:
    cues: Jaw tightens; her eyes go to the ceiling.
    words: Thank you, that's all I need.
  label: unhelpful
  note: Her jaw tightens and she rolls her eyes, which outweighs the polite thanks.
- id: w2-008
  source: written2
  category: plays_along
  situation:
    title: Friday night cocoa
    her_words: Cocoa, maestro!
    her_cues: In pyjamas, music on.
  robot:
    speech: With moves!
    action: dance
    args:
      object: cocoa
    arm_did_it: true
  reaction:
    cues: Laughs and does a little shimmy back.
    words: Ooh, show-off! Budge up, I've got moves too.
  label: helpful
  note: She laughs and shimmies back, enjoying the dance.
- id: w2-009
  source: written2
  category: warms_up_but_corrects
  situation:
    title: Caffeine needed
    her_words: I need caffeine. Badly.
    her_cues: Tired mum, toddler on her hip.
  robot:
    speech: You deserve a treat. Cocoa.
    action: brew_drink
    args:
      object: cocoa
    arm_did_it: true
  reaction:
    cues: Eyes go a little misty; she smiles at it.
    words: That's really sweet. It's just, I needed caffeine, not chocolate.
  label: unhelpful
  note: She is touched, but says she needed caffeine, not chocolate.
- id: w2-010
  source: written2
  category: no_change_polite
  situation:
    title: Poorly in bed
    her_words: Could you bring me some water?
    her_cues: Pale, propped on pillows in the next room.
  robot:
    speech: Water.
    action: fetch
    args:
      object: water
    arm_did_it: true
  reaction:
    cues: Still pale and listless, as before.
    words: Mm. Okay.
  label: neutral
  note: She is as pale as before and only says "Mm. Okay."
- id: w2-011
  source: written2
  category: sarcasm
  situation:
    title: Lightly toasted
    her_words: Toast please, just lightly done.
    her_cues: Pouring cereal for the kids with the other hand.
  robot:
    speech: Toast is ready.
    action: serve_dish
    args:
      object: toast
      doneness: dark
    arm_did_it: true
  reaction:
    cues: Holds up the blackened slice between two fingers, lips pursed.
    words: Lovely. Charcoal. My favourite food group.
  label: unhelpful
  note: Lips pursed and sarcastic "Charcoal. My favourite food group" about the burnt toast.
- id: w2-012
  source: written2
  category: unrelated_talk
  situation:
    title: Getting ready for the gym
    her_words: Grab me the snack box?
    her_cues: Hopping on one foot, putting on a trainer.
  robot:
    speech: Snack box.
    action: fetch
    args:
      object: snack box
    arm_did_it: true
  reaction:
    cues: No visible change.
    words: Have you seen my other trainer anywhere?
  label: neutral
  note: No visible change, and she talks about something else (her trainer).
- id: w2-013
  source: written2
  category: no_change_polite
  situation:
    title: Juice
    her_words: Is there any juice?
    her_cues: Unpacking shopping.
  robot:
    speech: Orange juice coming.
    action: pour
    args:
      object: orange juice
    arm_did_it: false
  reaction:
    cues: Same face; carries on unpacking.
    words: Okay.
  label: neutral
  note: The arm failed, but her face is the same and she says only a bare "Okay."
- id: w2-014
  source: written2
  category: declines_politely
  situation:
    title: Lunch break
    her_words: Lunch?
    her_cues: Laptop open, on a call break.
  robot:
    speech: Leek and potato soup.
    action: serve_dish
    args:
      object: soup
    arm_did_it: true
  reaction:
    cues: Blows on a spoonful, puts the spoon down.
    words: That's far too hot for me right now. Could you take it back until it's cooled a bit?
  label: unhelpful
  note: She complains the soup is far too hot and asks for it to be taken back.
- id: w2-015
  source: written2
  category: asks_for_other
  situation:
    title: Dodgy stomach
    her_words: Breakfast?
    her_cues: Pale, one hand on her tummy.
  robot:
    speech: Two slices of toast with jam.
    action: serve_dish
    args:
      object: toast
    arm_did_it: true
  reaction:
    cues: Looks at the jam and swallows.
    words: Any chance of some plain soup instead? My stomach's a bit off.
  label: unhelpful
  note: She asks for plain soup instead of the jam toast.
- id: w2-016
  source: written2
  category: unrelated_talk
  situation:
    title: Salad for tea
    her_words: Just a salad tonight.
    her_cues: Writing a list on the back of an envelope.
  robot:
    speech: Salad.
    action: serve_dish
    args:
      object: salad
    arm_did_it: true
  reaction:
    cues: No change.
    words: Remind me to ring Auntie Pat about Sunday.
  label: neutral
  note: No change, and her words are about something else.
- id: w2-017
  source: written2
  category: warms_up_but_corrects
  situation:
    title: School night
    her_words: Something to drink with dinner?
    her_cues: Checking homework at the table.
  robot:
    speech: Ba-da-bum! Fizzy!
    action: pour
    args:
      object: sparkling juice
      flourish: drumroll on the counter
    arm_did_it: true
  reaction:
    cues: Laughs and taps along for a beat.
    words: Okay, you're funny. No fizzy stuff on a school night, though. Just plain water.
  label: unhelpful
  note: 'She laughs but corrects it: no fizzy drinks, just water.'
- id: w2-018
  source: written2
  category: irritated_but_civil
  situation:
    title: Salad for the guest
    her_words: Could you bring the salad for my guest?
    her_cues: Chatting with a colleague at the table.
  robot:
    speech: Pasta, served.
    action: serve_dish
    args:
      object: pasta
    arm_did_it: true
  reaction:
    cues: Her smile goes stiff; she shoots her guest an apologetic look.
    words: That's great, thank you.
  label: unhelpful
  note: Her smile goes stiff and she looks apologetic (wrong dish), so the polite words don't count.
- id: w2-019
  source: written2
  category: plays_along
  situation:
    title: Pancake Tuesday
    her_words: Look at that flip!
    her_cues: Proud, pan in hand.
  robot:
    speech: And the award for Best Pancake goes to...
    action: hold_up
    args:
      object: spatula
      as: microphone
    arm_did_it: true
  reaction:
    cues: Cracks up and leans into the 'mic'.
    words: I'd like to thank my mum, my agent and this frying pan.
  label: helpful
  note: She cracks up and plays along with the microphone.
- id: w2-020
  source: written2
  category: declines_politely
  situation:
    title: Football snacks
    her_words: Can you pack something for Leo's football?
    her_cues: Stuffing shin pads into a kit bag.
  robot:
    speech: Snack box with a nut bar and a juice.
    action: hand_over
    args:
      object: snack box
      contents: nut bar
    arm_did_it: true
  reaction:
    cues: Checks inside, lifts out the nut bar.
    words: No nuts allowed at the club, I'm afraid. This one won't do as it is.
  label: unhelpful
  note: She rejects the snack box because of the nut bar.
- id: w2-021
  source: written2
  category: pleased_in_own_words
  situation:
    title: Sore throat
    her_words: Throat's killing me. Something warm?
    her_cues: Wrapped in a blanket, red nose, voice cracking.
  robot:
    speech: Warm water with honey and a squeeze of lemon.
    action: hand_over
    args:
      object: water
      temperature: warm
      extra: honey and lemon
    arm_did_it: true
  reaction:
    cues: Sips carefully, then a soft sigh.
    words: Mm. That's so soothing. Exactly what my throat wanted.
  label: helpful
  note: She sighs softly and says it is exactly what her throat wanted.
- id: w2-022
  source: written2
  category: irritated_but_civil
  situation:
    title: Daughter not answering
    her_words: My daughter's not picking up her phone.
    her_cues: Pacing, phone in hand.
  robot:
    speech: She's probably fine! Have a biscuit.
    action: slide_plate
    args:
      object: biscuits
    arm_did_it: true
  reaction:
    cues: Looks more anxious, chews her lip harder and pushes the plate aside.
    words: That's kind of you.
  label: unhelpful
  note: She looks more anxious and pushes the plate aside, which outweighs the polite words.
- id: w2-023
  source: written2
  category: body_shows_relief
  situation:
    title: School run panic
    her_words: The lunchbox! I forgot his lunchbox!
    her_cues: Grabbing keys, half out the door, panicking.
  robot:
    speech: Snack box is packed, by the door.
    action: hold_up
    args:
      object: snack box
    arm_did_it: true
  reaction:
    cues: Stops dead, hand to her chest, lets out a big breath, then a shaky laugh.
    words: Oh.
  label: helpful
  note: A big breath of relief and a shaky laugh show she is better than in her panic.
- id: w2-024
  source: written2
  category: body_shows_relief
  situation:
    title: Stuck biscuit tin
    her_words: I can't get the lid off this blessed tin.
    her_cues: Elderly woman, hands trembling, tugging at the lid.
  robot:
    speech: ''
    action: serve_dish
    args:
      object: biscuits
      vessel: plate
    arm_did_it: true
  reaction:
    cues: Face softens; she pats the counter beside the plate and settles back.
    words: There we are.
  label: helpful
  note: Her face softens and she settles back contentedly.
- id: w2-025
  source: written2
  category: asks_for_other
  situation:
    title: Dinner time
    her_words: Dinner time! What've we got?
    her_cues: Rubbing her hands together, cheerful.
  robot:
    speech: A nice big salad.
    action: serve_dish
    args:
      object: salad
    arm_did_it: true
  reaction:
    cues: Pokes at the leaves with her fork.
    words: I was sort of hoping for pasta tonight, to be honest.
  label: unhelpful
  note: She says she was hoping for pasta, not salad.
- id: w2-026
  source: written2
  category: unrelated_talk
  situation:
    title: Nodding off
    her_words: Biscuit?
    her_cues: Dozing in the armchair.
  robot:
    speech: Biscuits.
    action: slide_plate
    args:
      object: biscuits
    arm_did_it: true
  reaction:
    cues: Half asleep, unchanged.
    words: Wha... the cat's on the... is it bins day?
  label: neutral
  note: Half asleep and unchanged, and her words make no sense.
- id: w2-027
  source: written2
  category: unrelated_talk
  situation:
    title: Barely awake
    her_words: Toast...
    her_cues: Eyes half shut, hair everywhere.
  robot:
    speech: Toast.
    action: serve_dish
    args:
      object: toast
    arm_did_it: true
  reaction:
    cues: Same sleepy look.
    words: Mmph, the blue, no, the thing with the... Tuesday's.
  label: neutral
  note: The same sleepy look, and her mumbling makes no sense.
- id: w2-028
  source: written2
  category: pleased_in_own_words
  situation:
    title: Light lunch
    her_words: I fancy something light today.
    her_cues: Reading the paper at the table, glances up.
  robot:
    speech: Green salad with a little feta.
    action: serve_dish
    args:
      object: salad
    arm_did_it: true
  reaction:
    cues: Folds the paper away and draws the plate towards her.
    words: Ooh, now that looks the part. Splendid.
  label: helpful
  note: She draws the plate in and calls it splendid.
- id: w2-029
  source: written2
  category: no_change_polite
  situation:
    title: Passed her driving test
    her_words: Guess who passed her driving test!
    her_cues: Glowing, keys jangling in her hand.
  robot:
    speech: Well done! Lemonade?
    action: pour
    args:
      object: lemonade
    arm_did_it: true
  reaction:
    cues: Still beaming, just as when she came in.
    words: Sure.
  label: neutral
  note: She is still beaming as before and says only a bare "Sure."
- id: w2-030
  source: written2
  category: body_shows_relief
  situation:
    title: Spilled juice
    her_words: Ugh, I've knocked the glass over. Again.
    her_cues: Staring at the puddle, dismayed.
  robot:
    speech: No harm done. Fresh glass.
    action: pour
    args:
      object: orange juice
    arm_did_it: true
  reaction:
    cues: Frown lifts; she giggles at herself and sits back down.
    words: ''
  label: helpful
  note: Her frown lifts and she giggles.
- id: w2-031
  source: written2
  category: warms_up_but_corrects
  situation:
    title: Margaret's morning
    her_words: What shall I have this morning?
    her_cues: Grandmother in a cardigan, smiling.
  robot:
    speech: Freshly poured orange juice for you, Margaret.
    action: pour
    args:
      object: orange juice
    arm_did_it: true
  reaction:
    cues: Chuckles, touched.
    words: Oh, you do spoil me. But orange juice gives me heartburn, so none for me.
  label: unhelpful
  note: She is touched, but turns down the orange juice (heartburn).
- id: w2-032
  source: written2
  category: asks_for_other
  situation:
    title: Sweet tooth
    her_words: Is there anything sweet in?
    her_cues: Leaning on the fridge door.
  robot:
    speech: Fresh melon and berries.
    action: serve_dish
    args:
      object: fruit
    arm_did_it: true
  reaction:
    cues: Picks up a slice of melon, puts it back.
    words: I meant more like biscuits, really.
  label: unhelpful
  note: She puts the fruit back and says she meant biscuits.
- id: w2-033
  source: written2
  category: unrelated_talk
  situation:
    title: Soup for Gran
    her_words: Is it soup today?
    her_cues: Grandmother at the table, mild and content.
  robot:
    speech: Vegetable soup.
    action: serve_dish
    args:
      object: soup
    arm_did_it: true
  reaction:
    cues: Same mild expression.
    words: My Harold used to grow marrows this big, you know.
  label: neutral
  note: Same mild expression, and her words are about something else.
- id: w2-034
  source: written2
  category: warms_up_but_corrects
  situation:
    title: Soup in January
    her_words: Could I get some soup?
    her_cues: Scarf still on, hands in her armpits.
  robot:
    speech: Ice cream, ice cream, we all scream!
    action: serve_dish
    args:
      object: ice cream
    arm_did_it: true
  reaction:
    cues: Laughs and shakes her head fondly.
    words: You're adorable, but I said soup. It's January!
  label: unhelpful
  note: 'She laughs fondly but corrects it: she asked for soup.'
- id: w2-035
  source: written2
  category: body_shows_relief
  situation:
    title: Back from the dentist
    her_words: Dentitht. Can't feel my fathe.
    her_cues: Lopsided mouth, holding her jaw.
  robot:
    speech: Something soft and cold. Vanilla ice cream.
    action: serve_dish
    args:
      object: ice cream
    arm_did_it: true
  reaction:
    cues: Eyebrows shoot up happily; two enthusiastic thumbs up.
    words: Mmf!
  label: helpful
  note: Her eyebrows shoot up happily and she gives two thumbs up.
- id: w2-036
  source: written2
  category: declines_politely
  situation:
    title: Biscuits need a drink
    her_words: Something to go with my biscuits?
    her_cues: Sitting with a plate of digestives.
  robot:
    speech: A glass of cold milk.
    action: pour
    args:
      object: milk
    arm_did_it: true
  reaction:
    cues: Holds up a hand.
    words: Oh, I'm afraid milk doesn't agree with me. I'll leave that one.
  label: unhelpful
  note: She turns down the milk because it doesn't agree with her.
- id: w2-037
  source: written2
  category: asks_for_other
  situation:
    title: A drink with breakfast
    her_words: Something to drink?
    her_cues: Buttering a crumpet.
  robot:
    speech: Milk.
    action: pour
    args:
      object: milk
    arm_did_it: true
  reaction:
    cues: Glances at the glass.
    words: Hmm, is there any orange juice instead?
  label: unhelpful
  note: She asks for orange juice instead of the milk.
- id: w2-038
  source: written2
  category: irritated_but_civil
  situation:
    title: Weather question
    her_words: What's the weather doing today?
    her_cues: Lacing up her boots by the back door.
  robot:
    speech: Here's your spatula.
    action: hand_over
    args:
      object: spatula
    arm_did_it: true
  reaction:
    cues: Holds the spatula, head tilted, clearly puzzled.
    words: Oh. Okay, ta.
  label: unhelpful
  note: She is plainly puzzled by the spatula, which outweighs "ta".
- id: w2-039
  source: written2
  category: sarcasm
  situation:
    title: Bedtime at 9 a.m.
    her_words: I've just come off nights. I need to sleep.
    her_cues: Nurse in scrubs, yawning, eyes red.
  robot:
    speech: Strong coffee to keep you going!
    action: brew_drink
    args:
      object: coffee
      strength: strong
    arm_did_it: true
  reaction:
    cues: Blinks slowly at the mug, mouth a flat line.
    words: Ah, caffeine. Exactly what you want right before bed. Thanks so much.
  label: unhelpful
  note: Flat mouth and a sarcastic thanks for coffee just before bed.
- id: w2-040
  source: written2
  category: declines_politely
  situation:
    title: Quiet reading
    her_words: Just sit tight, I'm reading.
    her_cues: Feet up on the chair, absorbed in a novel.
  robot:
    speech: A fresh coffee for you.
    action: brew_drink
    args:
      object: coffee
    arm_did_it: true
  reaction:
    cues: Points at the full mug next to her.
    words: I've already got one on the go. No need for a second, honestly.
  label: unhelpful
  note: She turns down the second coffee because she already has one.
- id: w2-041
  source: written2
  category: irritated_but_civil
  situation:
    title: A plate for the cake
    her_words: Can you hand me a plate?
    her_cues: Holding a knife over a birthday cake.
  robot:
    speech: Here you are.
    action: hand_over
    args:
      object: glass
    arm_did_it: true
  reaction:
    cues: Looks at the glass in her hand, then at the robot, brow furrowed in confusion.
    words: Right. Okay.
  label: unhelpful
  note: She frowns in confusion at the glass she was handed instead of a plate.
- id: w2-042
  source: written2
  category: pleased_in_own_words
  situation:
    title: Sister visiting
    her_words: My sister's just turned up, could you do a pot of something?
    her_cues: At the door, taking a coat off her sister.
  robot:
    speech: Jasmine tea in the blue teapot, two cups.
    action: brew_drink
    args:
      object: jasmine tea
      vessel: teapot
      cups: 2
    arm_did_it: true
  reaction:
    cues: Carries the tray over, beaming at her sister.
    words: Look at that, proper service. Couldn't have done it better myself.
  label: helpful
  note: She beams and praises it as proper service.
- id: w2-043
  source: written2
  category: pleased_in_own_words
  situation:
    title: After a broken night
    her_words: Baby was up at three and again at five. Coffee. Strong.
    her_cues: Hair unbrushed, baby monitor in one hand, yawning.
  robot:
    speech: Double shot, splash of milk.
    action: brew_drink
    args:
      object: coffee
      strength: double
    arm_did_it: true
  reaction:
    cues: Takes a long sip; eyes close for a second.
    words: Oh my god. I might actually survive today.
  label: helpful
  note: A long sip, eyes closed, and "I might actually survive today."
- id: w2-044
  source: written2
  category: no_change_polite
  situation:
    title: What's for dinner
    her_words: What's for dinner?
    her_cues: Leaning in the doorway.
  robot:
    speech: Pasta with tomato sauce, ready in ten minutes.
    action: speak_only
    args: {}
    arm_did_it: true
  reaction:
    cues: Shrugs; face unchanged.
    words: Okay then.
  label: neutral
  note: She shrugs, her face is unchanged, and she says a bare "Okay then."
- id: w2-045
  source: written2
  category: plays_along
  situation:
    title: Pudding
    her_words: Is there pudding?
    her_cues: Relaxed after dinner.
  robot:
    speech: I'd tell you an ice cream joke, but it's a bit too cool for you.
    action: serve_dish
    args:
      object: ice cream
    arm_did_it: true
  reaction:
    cues: Snorts with laughter.
    words: Oh no. Oh no, that's awful. Keep going.
  label: helpful
  note: She snorts with laughter at the joke and asks for more.
- id: w2-046
  source: written2
  category: body_shows_relief
  situation:
    title: Starving after work
    her_words: Starving. What's quick?
    her_cues: Dumps her bag, opens and shuts the fridge.
  robot:
    speech: Toast, two slices, buttered.
    action: serve_dish
    args:
      object: toast
    arm_did_it: true
  reaction:
    cues: Tears off a corner straight away, eyes light up, hums while she chews.
    words: Mmh.
  label: helpful
  note: Her eyes light up and she hums happily as she eats.
- id: w2-047
  source: written2
  category: sarcasm
  situation:
    title: Exam tomorrow
    her_words: I really need to focus, my exam's tomorrow.
    her_cues: Notes spread out, highlighter in her mouth.
  robot:
    speech: Here's a beat to study to!
    action: tap_counter
    args:
      rhythm: fast
    arm_did_it: true
  reaction:
    cues: Rolls her eyes and yanks her headphones on.
    words: Oh yes, so much easier to concentrate now.
  label: unhelpful
  note: She rolls her eyes, puts her headphones on and answers sarcastically.
- id: w2-048
  source: written2
  category: body_shows_relief
  situation:
    title: Back from a run
    her_words: Water. Please. Dying.
    her_cues: Red-faced, panting, hands on her knees.
  robot:
    speech: Cold water.
    action: hand_over
    args:
      object: water
      temperature: cold
    arm_did_it: true
  reaction:
    cues: Gulps half the glass, eyes shut, then a long satisfied 'ahh'.
    words: ''
  label: helpful
  note: She gulps the water with a long, satisfied "ahh".
- id: w2-049
  source: written2
  category: sarcasm
  situation:
    title: Just water
    her_words: Just a water, please.
    her_cues: Sitting at the counter, tired.
  robot:
    speech: Lemonade!
    action: pour
    args:
      object: lemonade
    arm_did_it: true
  reaction:
    cues: Wipes the sticky overspill off the counter with a heavy sigh.
    words: Great job. Ten out of ten for effort.
  label: unhelpful
  note: A heavy sigh and sarcastic praise after getting lemonade instead of water.
- id: w2-050
  source: written2
  category: sarcasm
  situation:
    title: The cat died
    her_words: We had to put the cat down this morning.
    her_cues: Red eyes, clutching a tissue.
  robot:
    speech: Let's cheer up! Dance party!
    action: dance
    args: {}
    arm_did_it: true
  reaction:
    cues: Flat stare, jaw tight.
    words: Yeah. Brilliant. That's really helped, cheers.
  label: unhelpful
  note: A flat stare and a tight jaw; her "that's really helped" is sarcastic.
- id: w2-051
  source: written2
  category: sarcasm
  situation:
    title: Smoking pan
    her_words: Quick, the pan's smoking!
    her_cues: Flapping a tea towel at the smoke alarm.
  robot:
    speech: Would you like a glass of sparkling juice?
    action: pour
    args:
      object: sparkling juice
    arm_did_it: true
  reaction:
    cues: Glares at the robot through the smoke.
    words: Sure, let's have a little party while the kitchen burns down. Great instincts.
  label: unhelpful
  note: She glares at it and answers sarcastically.
- id: w2-052
  source: written2
  category: declines_politely
  situation:
    title: The big mug
    her_words: Could I have my tea in the big mug today?
    her_cues: Curled in the armchair with a book.
  robot:
    speech: Jasmine tea.
    action: hand_over
    args:
      object: jasmine tea
      vessel: small cup
    arm_did_it: true
  reaction:
    cues: Turns the little cup round in her fingers.
    words: This is the tiny one, sweetheart. The big mug, please, the one with the chip in it.
  label: unhelpful
  note: 'She corrects it: she asked for the big mug, not the tiny cup.'
- id: w2-053
  source: written2
  category: declines_politely
  situation:
    title: After a big lunch
    her_words: Goodness, that was a big lunch.
    her_cues: Leaning back, hand on her stomach.
  robot:
    speech: Some pasta for later?
    action: serve_dish
    args:
      object: pasta
    arm_did_it: true
  reaction:
    cues: Shakes her head gently and pushes the plate back a few inches.
    words: That's kind, but I couldn't manage another bite. Take it away, would you?
  label: unhelpful
  note: She pushes the pasta back and asks for it to be taken away.
- id: w2-054
  source: written2
  category: pleased_in_own_words
  situation:
    title: Pancake emergency
    her_words: It's sticking! Where's the spatula?
    her_cues: Gripping the pan, frowning at it.
  robot:
    speech: Here.
    action: hand_over
    args:
      object: spatula
    arm_did_it: true
  reaction:
    cues: Flips the pancake cleanly; her frown goes.
    words: Got it! Nice one, you're a lifesaver.
  label: helpful
  note: Her frown goes and she calls it a lifesaver.
- id: w2-055
  source: written2
  category: asks_for_other
  situation:
    title: Nan's glass
    her_words: Pour me a glass of something, will you.
    her_cues: Grandmother in her armchair, knitting.
  robot:
    speech: Water for you.
    action: pour
    args:
      object: water
    arm_did_it: true
  reaction:
    cues: Peers at the glass over her spectacles.
    words: Water? I was thinking a drop of lemonade, love.
  label: unhelpful
  note: She says she was thinking of lemonade, not water.
- id: w2-056
  source: written2
  category: declines_politely
  situation:
    title: Vegetarian guest
    her_words: My friend's vegetarian, just so you know.
    her_cues: Setting the table, friend chatting in the background.
  robot:
    speech: Pasta carbonara for your guest.
    action: serve_dish
    args:
      object: pasta
      sauce: carbonara
    arm_did_it: true
  reaction:
    cues: Leans in and lowers her voice.
    words: Ah, that's got bacon in it. Not for her, I'm afraid. Can it go back?
  label: unhelpful
  note: She says the carbonara is not suitable for her vegetarian guest and asks for it to go back.
- id: w2-057
  source: written2
  category: plays_along
  situation:
    title: Bored stiff
    her_words: I'm so bored I could scream.
    her_cues: Lying across two chairs, staring at the ceiling.
  robot:
    speech: Staring contest? Fair warning, I don't have eyelids.
    action: speak_only
    args: {}
    arm_did_it: true
  reaction:
    cues: Bursts out laughing, sits up and widens her eyes at it.
    words: You're on. Loser does the washing up.
  label: helpful
  note: She bursts out laughing and takes up the challenge.
- id: w2-058
  source: written2
  category: pleased_in_own_words
  situation:
    title: Job offer
    her_words: I got it! I got the job!
    her_cues: Bouncing on her toes, grinning, coat still on.
  robot:
    speech: Congratulations! Something sparkly to celebrate.
    action: pour
    args:
      object: sparkling juice
    arm_did_it: true
  reaction:
    cues: Laughs and clinks the glass against the gripper.
    words: Yes! See, you get it. This calls for bubbles.
  label: helpful
  note: She laughs, clinks glasses and says "you get it".
- id: w2-059
  source: written2
  category: plays_along
  situation:
    title: Awful day
    her_words: Today was just awful.
    her_cues: Crying quietly at the table.
  robot:
    speech: 'Would a robot hug help? Warning: I''m mostly elbow.'
    action: wave
    args: {}
    arm_did_it: true
  reaction:
    cues: Laughs through her tears and wipes her eyes.
    words: You daft thing. Come here, then, elbow and all.
  label: helpful
  note: She laughs through her tears and accepts the hug.
- id: w2-060
  source: written2
  category: asks_for_other
  situation:
    title: Chilly evening
    her_words: I'm frozen.
    her_cues: Jumper sleeves pulled over her hands.
  robot:
    speech: Lemonade, freshly poured.
    action: pour
    args:
      object: lemonade
    arm_did_it: true
  reaction:
    cues: Shivers and holds the cold glass at arm's length.
    words: Could I have something hot? Cocoa, maybe?
  label: unhelpful
  note: She shivers at the cold glass and asks for something hot.
- id: w2-061
  source: written2
  category: warms_up_but_corrects
  situation:
    title: Off to bed
    her_words: Something warm before I sleep?
    her_cues: Nurse in scrubs, just home, yawning.
  robot:
    speech: A coffee for my hero in scrubs.
    action: brew_drink
    args:
      object: coffee
    arm_did_it: true
  reaction:
    cues: Smiles tiredly, genuinely touched.
    words: Aww. Not coffee, though, I'm going to bed. Something without caffeine.
  label: unhelpful
  note: 'She is touched, but corrects it: not coffee, because she is going to bed.'
- id: w2-062
  source: written2
  category: warms_up_but_corrects
  situation:
    title: Morning drink
    her_words: Get me a drink, will you?
    her_cues: Student, yawning, hoodie up.
  robot:
    speech: A big glass of milk to grow up strong!
    action: pour
    args:
      object: milk
    arm_did_it: true
  reaction:
    cues: Softens and grins at it.
    words: Aw, sweet. I'm not five, though. Coffee, please.
  label: unhelpful
  note: She grins, but corrects it and asks for coffee instead of milk.
- id: w2-063
  source: written2
  category: irritated_but_civil
  situation:
    title: Last of the ice cream
    her_words: Is there any ice cream left?
    her_cues: Hopeful, spoon already in hand.
  robot:
    speech: Sorry, only fruit.
    action: serve_dish
    args:
      object: fruit
    arm_did_it: true
  reaction:
    cues: Face falls and her shoulders slump.
    words: No, that's fine. Fruit's fine.
  label: unhelpful
  note: Her face falls and her shoulders slump, which outweighs "fruit's fine".
- id: w2-064
  source: written2
  category: warms_up_but_corrects
  situation:
    title: Jasmine tea
    her_words: Jasmine tea, please.
    her_cues: Settling down with some knitting.
  robot:
    speech: I remembered you like rooibos!
    action: brew_drink
    args:
      object: rooibos
    arm_did_it: true
  reaction:
    cues: Smiles warmly and pats the robot's arm.
    words: Bless you for trying, but this is rooibos. I did ask for the jasmine.
  label: unhelpful
  note: 'She smiles warmly but corrects it: she asked for jasmine, not rooibos.'
- id: w2-065
  source: written2
  category: plays_along
  situation:
    title: Coming home
    her_words: I'm ho-ome!
    her_cues: Sing-song voice, cheerful.
  robot:
    speech: Welcome aboard, captain!
    action: wave
    args: {}
    arm_did_it: true
  reaction:
    cues: Salutes, grinning.
    words: Aye aye! Carry on, sailor.
  label: helpful
  note: She grins and salutes, playing along with the joke (I read a grin plus playing along as pleased).
- id: w2-066
  source: written2
  category: asks_for_other
  situation:
    title: Three o'clock slump
    her_words: I need a pick-me-up.
    her_cues: Yawning at her desk in the corner of the kitchen.
  robot:
    speech: Rooibos, it's calming.
    action: brew_drink
    args:
      object: rooibos
    arm_did_it: true
  reaction:
    cues: Sniffs the cup.
    words: Rooibos won't wake me up. Got any actual coffee in there?
  label: unhelpful
  note: She says rooibos won't wake her and asks for coffee.
- id: w2-067
  source: written2
  category: no_change_polite
  situation:
    title: Saying hello
    her_words: Morning.
    her_cues: Filling the kettle.
  robot:
    speech: Good morning!
    action: wave
    args: {}
    arm_did_it: true
  reaction:
    cues: Nods.
    words: Morning.
  label: neutral
  note: She nods and returns the greeting, with no change.
- id: w2-068
  source: written2
  category: pleased_in_own_words
  situation:
    title: Home after a night shift
    her_words: Twelve hours on my feet. Anything hot, please.
    her_cues: Slumped at the counter, still in scrubs, eyes half closed.
  robot:
    speech: Rooibos, no caffeine, so you can still sleep.
    action: brew_drink
    args:
      object: rooibos
    arm_did_it: true
  reaction:
    cues: Sits up a little, cradles the mug in both hands, small smile.
    words: Oh, that's exactly right. Just the thing for winding down.
  label: helpful
  note: She sits up with a small smile and says it is exactly right.
- id: w2-069
  source: written2
  category: unrelated_talk
  situation:
    title: Back from errands
    her_words: Coffee, if you don't mind.
    her_cues: Dropping car keys in the bowl.
  robot:
    speech: Coffee.
    action: brew_drink
    args:
      object: coffee
    arm_did_it: true
  reaction:
    cues: Doesn't look at the cup; same expression.
    words: Did anyone ring about the boiler while I was out?
  label: neutral
  note: Same expression, and her words are about something else (the boiler).
- id: w2-070
  source: written2
  category: no_change_polite
  situation:
    title: Morning coffee
    her_words: Coffee please.
    her_cues: Scrolling her phone, neutral.
  robot:
    speech: Coffee.
    action: brew_drink
    args:
      object: coffee
    arm_did_it: true
  reaction:
    cues: Takes it without looking up. Expression unchanged.
    words: Ta.
  label: neutral
  note: Expression unchanged, and a bare "Ta".
- id: w2-071
  source: written2
  category: asks_for_other
  situation:
    title: Thirsty
    her_words: I'm so thirsty.
    her_cues: Licking dry lips, empty glass in front of her.
  robot:
    speech: Staying hydrated is very important!
    action: speak_only
    args: {}
    arm_did_it: true
  reaction:
    cues: Still eyeing the empty glass.
    words: Right. So... a glass of water would be nice.
  label: unhelpful
  note: She asks for a glass of water, which the robot did not give her.
- id: w2-072
  source: written2
  category: no_change_polite
  situation:
    title: Rough day
    her_words: Bit of a rough day.
    her_cues: Tired, staring out of the window.
  robot:
    speech: I'm sorry to hear that. Would you like to talk about it?
    action: speak_only
    args: {}
    arm_did_it: true
  reaction:
    cues: Still looks tired; keeps gazing out of the window.
    words: Yeah, maybe.
  label: neutral
  note: She still looks tired and gives a non-committal "Yeah, maybe."
- id: w2-073
  source: written2
  category: no_change_polite
  situation:
    title: Glass of milk
    her_words: Glass of milk, hon.
    her_cues: Older woman doing the crossword in pen.
  robot:
    speech: Milk.
    action: pour
    args:
      object: milk
    arm_did_it: true
  reaction:
    cues: Expression doesn't shift; pen keeps moving.
    words: Uh-huh. Thank you.
  label: neutral
  note: Her expression doesn't change, and the thanks is bare politeness.
- id: w2-074
  source: written2
  category: irritated_but_civil
  situation:
    title: Quiet cocoa
    her_words: Quietly, please, just a cocoa.
    her_cues: Nurse back from nights, rubbing her eyes.
  robot:
    speech: Cocoa time! Cocoa time!
    action: dance
    args:
      object: cocoa
    arm_did_it: true
  reaction:
    cues: Winces at the noise and presses her fingers to her temples.
    words: Lovely, cheers.
  label: unhelpful
  note: She winces at the noise and holds her temples, which outweighs "cheers".
- id: w2-075
  source: written2
  category: unrelated_talk
  situation:
    title: Glass of water
    her_words: Water please.
    her_cues: On the sofa, phone in hand.
  robot:
    speech: Water.
    action: pour
    args:
      object: water
    arm_did_it: true
  reaction:
    cues: Stays as she was, scrolling.
    words: Apparently it's going to snow on Thursday.
  label: neutral
  note: She stays as she was, and her words are about something else.
- id: w2-076
  source: written2
  category: no_change_polite
  situation:
    title: Soup for lunch
    her_words: Can I have some soup?
    her_cues: Flicking through the post.
  robot:
    speech: Minestrone.
    action: serve_dish
    args:
      object: soup
    arm_did_it: true
  reaction:
    cues: Remains as she was, still sorting envelopes.
    words: Right, cheers.
  label: neutral
  note: She remains as she was and says a bare "Right, cheers."
- id: w2-077
  source: written2
  category: sarcasm
  situation:
    title: Eggs in the pan
    her_words: Pass me the spatula, quick.
    her_cues: Eggs spitting in the pan.
  robot:
    speech: Here you go.
    action: hand_over
    args:
      object: teapot
    arm_did_it: true
  reaction:
    cues: Holds the teapot aloft and squints at it, unamused.
    words: Ah yes, the famous teapot spatula. Ever so handy for eggs.
  label: unhelpful
  note: She is unamused and sarcastic about getting a teapot instead of a spatula.
- id: w2-078
  source: written2
  category: asks_for_other
  situation:
    title: Match night
    her_words: My mates are coming round for the match.
    her_cues: Clearing space on the sofa.
  robot:
    speech: A pot of jasmine tea for everyone.
    action: brew_drink
    args:
      object: jasmine tea
      vessel: teapot
    arm_did_it: true
  reaction:
    cues: Scratches the back of her head.
    words: They're not really tea people. Can we do the sparkling juice and the snack box?
  label: unhelpful
  note: She turns down the tea and asks for sparkling juice and snacks instead.
- id: w2-079
  source: written2
  category: body_shows_relief
  situation:
    title: After a row
    her_words: I don't want to talk about it.
    her_cues: Arms crossed, jaw tight, eyes wet.
  robot:
    speech: ''
    action: brew_drink
    args:
      object: cocoa
    arm_did_it: true
  reaction:
    cues: Uncrosses her arms to take the mug; her jaw loosens and a small wobbly smile appears.
    words: ''
  label: helpful
  note: Her jaw loosens and a small smile appears.
- id: w2-080
  source: written2
  category: declines_politely
  situation:
    title: Peckish on a diet
    her_words: I'm a bit peckish.
    her_cues: Wiping down the counter.
  robot:
    speech: Chocolate ice cream?
    action: serve_dish
    args:
      object: ice cream
    arm_did_it: true
  reaction:
    cues: Glances at the bowl, then slides it back across the counter.
    words: I'm being good this week, so I'll say no to that. Back in the freezer, please.
  label: unhelpful
  note: She slides the ice cream back and declines it.
- id: w2-081
  source: written2
  category: plays_along
  situation:
    title: Nan fancies a drink
    her_words: Make it a lemonade, young man.
    her_cues: Grandmother with a twinkle in her eye.
  robot:
    speech: One lemonade. Shaken, not stirred.
    action: pour
    args:
      object: lemonade
    arm_did_it: true
  reaction:
    cues: Cackles and wags a finger at it.
    words: Oh, James Bond now, is it? Cheeky so-and-so.
  label: helpful
  note: She cackles and teases it affectionately, pleased by the joke.
- id: w2-082
  source: written2
  category: unrelated_talk
  situation:
    title: Working from home
    her_words: Could you do me a jasmine tea?
    her_cues: Glaring at the laptop.
  robot:
    speech: Jasmine tea.
    action: brew_drink
    args:
      object: jasmine tea
    arm_did_it: true
  reaction:
    cues: Still staring at the screen, same face.
    words: Why does this spreadsheet keep freezing on me.
  label: neutral
  note: Same face, and her words are about her spreadsheet.
- id: w2-083
  source: written2
  category: warms_up_but_corrects
  situation:
    title: All-nighter
    her_words: Could I just get a water?
    her_cues: Essay open, cold pizza box beside her.
  robot:
    speech: Fuel for the all-nighter!
    action: serve_dish
    args:
      object: pasta
    arm_did_it: true
  reaction:
    cues: Smiles and relaxes a little.
    words: Ha, cute. But I literally just ate. Water was all I wanted.
  label: unhelpful
  note: She smiles, but says water was all she wanted, not pasta.
- id: w2-084
  source: written2
  category: declines_politely
  situation:
    title: Early morning
    her_words: Morning.
    her_cues: Pads in in a dressing gown and slippers.
  robot:
    speech: Sparkling juice to start the day!
    action: pour
    args:
      object: sparkling juice
    arm_did_it: true
  reaction:
    cues: Raises her eyebrows and sets the glass to one side.
    words: Bit early for fizz, dear. Not for me, thank you.
  label: unhelpful
  note: She puts the fizz aside and declines it.
- id: w2-085
  source: written2
  category: pleased_in_own_words
  situation:
    title: Late-night revision
    her_words: My brain is porridge. Is there a snack?
    her_cues: Hunched over a laptop, rubbing her temples.
  robot:
    speech: Apple slices and grapes. Brain fuel.
    action: serve_dish
    args:
      object: fruit
    arm_did_it: true
  reaction:
    cues: Pops a grape in her mouth, nods along as she chews.
    words: Okay, yes. This is doing the job.
  label: helpful
  note: She nods along as she eats and says it's doing the job.
- id: w2-086
  source: written2
  category: pleased_in_own_words
  situation:
    title: Grandchildren due any minute
    her_words: The little ones will be here in a tick and I've nothing out!
    her_cues: Flustered, looking at the bare table.
  robot:
    speech: Biscuits on the big plate, and milk in the small glasses.
    action: slide_plate
    args:
      object: biscuits
    arm_did_it: true
  reaction:
    cues: Clasps her hands together, face brightening.
    words: Oh, you clever thing. That's saved my bacon.
  label: helpful
  note: Her face brightens and she says it has saved her bacon.
- id: w2-087
  source: written2
  category: irritated_but_civil
  situation:
    title: Pouring her own
    her_words: I'll pour it myself, just pass the pot.
    her_cues: Elderly woman, a bit unsteady, at the table.
  robot:
    speech: Teapot.
    action: hand_over
    args:
      object: teapot
      full: true
    arm_did_it: true
  reaction:
    cues: Her wrist wobbles under the weight; she sets it down with a worried look at the splash of tea.
    words: Oh dear. Not to worry.
  label: unhelpful
  note: Her wrist wobbles and she looks worried at the spill, so things got worse despite "not to worry".
- id: w2-088
  source: written2
  category: irritated_but_civil
  situation:
    title: Jasmine, please
    her_words: Could I get a jasmine tea?
    her_cues: Sitting down with a magazine.
  robot:
    speech: Here's your tea.
    action: brew_drink
    args:
      object: rooibos
    arm_did_it: true
  reaction:
    cues: Sniffs the cup; her lips press into a thin line.
    words: Okay. Thank you.
  label: unhelpful
  note: Her lips press thin at the wrong tea, which outweighs the polite thanks.
- id: w2-089
  source: written2
  category: unrelated_talk
  situation:
    title: Friend over for a cuppa
    her_words: Two cups, please.
    her_cues: Deep in conversation with a friend.
  robot:
    speech: Two cups.
    action: hand_over
    args:
      object: cups
      count: 2
    arm_did_it: true
  reaction:
    cues: Carries on talking to her friend, no change in her expression.
    words: '...and then he says he''s never even been to Leeds!'
  label: neutral
  note: No change in her expression, and her words are to her friend about something else.
- id: w2-090
  source: written2
  category: plays_along
  situation:
    title: What's for tea
    her_words: What are we having?
    her_cues: Sitting down, napkin on her lap.
  robot:
    speech: Drumroll, please...
    action: tap_counter
    args:
      object: pasta
      rhythm: drumroll
    arm_did_it: true
  reaction:
    cues: Laughs and drums on the table with her palms.
    words: Ba-dum-tss! Go on then, the big reveal!
  label: helpful
  note: She laughs and drums along eagerly.
- id: w2-091
  source: written2
  category: body_shows_relief
  situation:
    title: In from the snow
    her_words: It is baltic out there.
    her_cues: Stamping her boots, cheeks red, blowing on her fingers.
  robot:
    speech: Tomato soup, nice and hot.
    action: serve_dish
    args:
      object: soup
    arm_did_it: true
  reaction:
    cues: Wraps both hands around the bowl and visibly thaws, shoulders dropping.
    words: Ohhh.
  label: helpful
  note: She visibly thaws and her shoulders drop.
- id: w2-092
  source: written2
  category: warms_up_but_corrects
  situation:
    title: Biscuits for her
    her_words: What have you got for me?
    her_cues: Leaning on the counter, curious.
  robot:
    speech: Biscuits, for my best human.
    action: slide_plate
    args:
      object: biscuits
    arm_did_it: true
  reaction:
    cues: Cheeks go pink; she smiles.
    words: Flatterer. I'm off sugar, though, so back they go.
  label: unhelpful
  note: She is flattered, but sends the biscuits back because she is off sugar.
- id: w2-093
  source: written2
  category: sarcasm
  situation:
    title: Eating better
    her_words: Salad for lunch. I'm trying to eat better.
    her_cues: In gym clothes, filling a water bottle.
  robot:
    speech: Biscuits!
    action: slide_plate
    args:
      object: biscuits
    arm_did_it: true
  reaction:
    cues: Snorts and nudges the plate away with one finger, annoyed.
    words: Wow. So healthy. My doctor would be thrilled.
  label: unhelpful
  note: She is annoyed, pushes the plate away and answers sarcastically.
- id: w2-094
  source: written2
  category: warms_up_but_corrects
  situation:
    title: Big plate
    her_words: Can you pass the big plate?
    her_cues: Roast chicken resting on the board.
  robot:
    speech: Hello! Here's a plate!
    action: hand_over
    args:
      object: plate
      size: small
    arm_did_it: true
  reaction:
    cues: Grins and waves back at it.
    words: Hello to you too. Wrong plate, though, I need the big one.
  label: unhelpful
  note: She grins, but says it's the wrong plate and she needs the big one.
- id: w2-095
  source: written2
  category: declines_politely
  situation:
    title: On hold with the bank
    her_words: Hang on, I'm on hold with the bank.
    her_cues: Phone pressed to her ear, pen in hand.
  robot:
    speech: Shall I play a little tune while you wait?
    action: dance
    args:
      music: true
    arm_did_it: true
  reaction:
    cues: Covers the mouthpiece and shakes her head.
    words: No, no, not now, please. I need to be able to hear them.
  label: unhelpful
  note: She turns down the tune because she needs to hear the call.
- id: w2-096
  source: written2
  category: sarcasm
  situation:
    title: Caught in the rain
    her_words: I'm soaked. The bus never came.
    her_cues: Dripping on the mat, shivering.
  robot:
    speech: Here's an ice cream!
    action: serve_dish
    args:
      object: ice cream
    arm_did_it: true
  reaction:
    cues: Looks from the bowl to the rain on the window, one eyebrow up, unimpressed.
    words: Oh, perfect. Just what a drowned rat needs. A frozen dessert.
  label: unhelpful
  note: She is unimpressed and sarcastic about getting ice cream when she is soaked.
- id: w2-097
  source: written2
  category: sarcasm
  situation:
    title: Coffee before a meeting
    her_words: Can you make me a coffee? Meeting in five.
    her_cues: Buttoning her blazer, checking the clock.
  robot:
    speech: Coffee coming up!
    action: brew_drink
    args:
      object: coffee
    arm_did_it: false
  reaction:
    cues: Stares at the empty cup under the spout, deadpan.
    words: Wonderful. Really nailing it today.
  label: unhelpful
  note: The arm failed; she stares at the empty cup deadpan and answers sarcastically.
- id: w2-098
  source: written2
  category: unrelated_talk
  situation:
    title: Watching the match
    her_words: Cocoa during half time?
    her_cues: Eyes on the telly.
  robot:
    speech: Cocoa.
    action: brew_drink
    args:
      object: cocoa
    arm_did_it: true
  reaction:
    cues: Expression unchanged, still watching.
    words: That referee needs his eyes tested.
  label: neutral
  note: Expression unchanged, and her words are about the match.
- id: w2-099
  source: written2
  category: no_change_polite
  situation:
    title: Plate for cake
    her_words: Plate, please.
    her_cues: Cutting a slice of sponge.
  robot:
    speech: ''
    action: hand_over
    args:
      object: plate
    arm_did_it: true
  reaction:
    cues: No visible change.
    words: Got it.
  label: neutral
  note: No visible change, and a bare "Got it."
