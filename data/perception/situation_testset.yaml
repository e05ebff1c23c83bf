# Situation perception test set for robochar (held-out, hand-labelled).
# Written by a helper session from imagined everyday home life, blind to the
# situation lexicon (situation.yaml) and to every scenario file; none of them
# were opened while writing. Each case: utterance + stage-direction cues,
# labelled with dialogue act, felt bodily states, plain (no emotion) and valence.
# Act rule: request if it contains a request; else greeting/farewell/thanks if
# it contains one; else question if it asks something; else statement.
version: 1
cases:
  # --- plain greetings / farewells / thanks ---
  - {id: S01, utterance: "Good morning.", cues: "Walks into the kitchen and hangs up her coat.", act: greeting, states: [], plain: true, valence: neu}
  - {id: S02, utterance: "Hi there.", cues: "", act: greeting, states: [], plain: true, valence: neu}
  - {id: S03, utterance: "Evening, robot.", cues: "Tomasz sets his keys on the counter.", act: greeting, states: [], plain: true, valence: neu}
  - {id: S04, utterance: "Hello.", cues: "Nods once and pulls out a chair.", act: greeting, states: [], plain: true, valence: neu}
  - {id: S05, utterance: "Morning.", cues: "Priya glances at the clock on the oven.", act: greeting, states: [], plain: true, valence: neu}
  - {id: S06, utterance: "Hey, I'm home.", cues: "", act: greeting, states: [], plain: true, valence: neu}
  - {id: S07, utterance: "Goodbye.", cues: "Picks up his briefcase and heads for the door.", act: farewell, states: [], plain: true, valence: neu}
  - {id: S08, utterance: "See you tonight.", cues: "", act: farewell, states: [], plain: true, valence: neu}
  - {id: S09, utterance: "I'm off to work now, bye.", cues: "Zips up her jacket.", act: farewell, states: [], plain: true, valence: neu}
  - {id: S10, utterance: "Goodnight.", cues: "Switches off the light over the sink.", act: farewell, states: [], plain: true, valence: neu}
  - {id: S11, utterance: "Catch you later.", cues: "Kofi pockets his phone and leaves.", act: farewell, states: [], plain: true, valence: neu}
  - {id: S12, utterance: "Thanks.", cues: "Takes the plate.", act: thanks, states: [], plain: true, valence: neu}
  - {id: S13, utterance: "Thank you for clearing the table.", cues: "", act: thanks, states: [], plain: true, valence: neu}
  - {id: S14, utterance: "Cheers.", cues: "Accepts the mug and sets it down beside the laptop.", act: thanks, states: [], plain: true, valence: neu}
  - {id: S15, utterance: "Thanks, that's all for now.", cues: "Mrs. Okafor folds the newspaper.", act: thanks, states: [], plain: true, valence: neu}
  # --- requests: plain ---
  - {id: S16, utterance: "Could you put the kettle on, please?", cues: "", act: request, states: [], plain: true, valence: neu}
  - {id: S17, utterance: "Pass me the salt.", cues: "Holds out a hand without looking up from the crossword.", act: request, states: [], plain: true, valence: neu}
  - {id: S18, utterance: "Would you mind loading the dishwasher?", cues: "", act: request, states: [], plain: true, valence: neu}
  - {id: S19, utterance: "Can you set a timer for twelve minutes?", cues: "Slides the tray into the oven.", act: request, states: [], plain: true, valence: neu}
  - {id: S20, utterance: "Please take the bins out before eight.", cues: "", act: request, states: [], plain: true, valence: neu}
  - {id: S21, utterance: "I'd like the oat milk, not the regular one.", cues: "Ingrid nudges her cereal bowl forward.", act: request, states: [], plain: true, valence: neu}
  - {id: S22, utterance: "Hi, grab the colander from the bottom cupboard, would you?", cues: "", act: request, states: [], plain: true, valence: neu}
  # --- requests: with bodily states ---
  - {id: S23, utterance: "Could I get a glass of water? My mouth is like sandpaper.", cues: "", act: request, states: [thirsty], plain: false, valence: neg}
  - {id: S24, utterance: "Make me something quick, I haven't eaten since breakfast.", cues: "Rubs his stomach.", act: request, states: [hungry], plain: false, valence: neg}
  - {id: S25, utterance: "Can you finish the washing-up for me? I'm completely wiped out.", cues: "Slumps onto the stool.", act: request, states: [tired], plain: false, valence: neg}
  - {id: S26, utterance: "Pour me some juice, please.", cues: "Licks her dry lips and swallows hard.", act: request, states: [thirsty], plain: false, valence: neg}
  - {id: S27, utterance: "Would you heat up some soup? I can't stop shivering.", cues: "Keeps her scarf on indoors.", act: request, states: [cold], plain: false, valence: neg}
  - {id: S28, utterance: "Fetch me the paracetamol from the top shelf.", cues: "Presses a hand to his forehead and winces.", act: request, states: [unwell], plain: false, valence: neg}
  - {id: S29, utterance: "Do the lunchboxes tonight, please, I can barely keep my eyes open.", cues: "Yawns into her sleeve.", act: request, states: [tired], plain: false, valence: neg}
  # --- requests: with emotion ---
  - {id: S30, utterance: "Oh, could you bake the cake for Leila's birthday? She's going to love it!", cues: "Claps her hands.", act: request, states: [], plain: false, valence: pos}
  - {id: S31, utterance: "Just clean it up. Now.", cues: "Jaw clenched, glaring at the spilled flour.", act: request, states: [], plain: false, valence: neg}
  - {id: S32, utterance: "Please, please hurry with the rice, the guests arrive in ten minutes!", cues: "Paces back and forth by the window.", act: request, states: [], plain: false, valence: neg}
  - {id: S33, utterance: "Put on some music, would you? Today was fantastic.", cues: "Grinning as he drops his bag.", act: request, states: [], plain: false, valence: pos}
  - {id: S34, utterance: "Can you throw out this milk? Ugh, it's gone off again.", cues: "Wrinkles her nose.", act: request, states: [], plain: false, valence: neg}
  - {id: S35, utterance: "Take these away, I don't want to look at them.", cues: "Pushes the photo album across the table, eyes wet.", act: request, states: [], plain: false, valence: neg}
  # --- look like requests but are not ---
  - {id: S36, utterance: "Can you believe this weather?", cues: "Stares out at the sheets of rain.", act: question, states: [], plain: false, valence: neg}
  - {id: S37, utterance: "I could do that tomorrow.", cues: "", act: statement, states: [], plain: true, valence: neu}
  - {id: S38, utterance: "Can you actually cook risotto, or is that just in the manual?", cues: "", act: question, states: [], plain: true, valence: neu}
  - {id: S39, utterance: "Would you look at that, the tomatoes finally ripened!", cues: "Leans toward the windowsill.", act: statement, states: [], plain: false, valence: pos}
  - {id: S40, utterance: "Can you even reach the top shelf with those arms?", cues: "Grinning, arms folded.", act: question, states: [], plain: false, valence: pos}
  - {id: S41, utterance: "You could have warned me the oven was hot.", cues: "Shakes out his fingers and scowls.", act: statement, states: [], plain: false, valence: neg}
  - {id: S42, utterance: "Would you believe it, Mum finally learned to send voice notes.", cues: "Chuckles at her phone.", act: statement, states: [], plain: false, valence: pos}
  - {id: S43, utterance: "I'd make pancakes if we had any flour.", cues: "", act: statement, states: [], plain: true, valence: neu}
  - {id: S44, utterance: "Can robots even taste things?", cues: "Tilts her head.", act: question, states: [], plain: true, valence: neu}
  - {id: S45, utterance: "Could I have left my glasses at Dad's?", cues: "Pats his shirt pockets.", act: question, states: [], plain: true, valence: neu}
  # --- tired ---
  - {id: S46, utterance: "I'm shattered.", cues: "Drops onto the sofa still in her work boots.", act: statement, states: [tired], plain: false, valence: neg}
  - {id: S47, utterance: "", cues: "Rubs his eyes, yawning widely, and rests his head on the counter.", act: statement, states: [tired], plain: false, valence: neg}
  - {id: S48, utterance: "Long shift. My legs feel like lead.", cues: "", act: statement, states: [tired], plain: false, valence: neg}
  - {id: S49, utterance: "Evening. Don't mind me, I'm running on fumes.", cues: "Shoulders hunched.", act: greeting, states: [tired], plain: false, valence: neg}
  - {id: S50, utterance: "Night-night, I'm dead on my feet.", cues: "", act: farewell, states: [tired], plain: false, valence: neg}
  - {id: S51, utterance: "What time is it? Feels like I've been up for two days.", cues: "Blinks slowly at the microwave display.", act: question, states: [tired], plain: false, valence: neg}
  - {id: S52, utterance: "The baby was up every hour last night.", cues: "Dark circles under her eyes; sips a cold coffee.", act: statement, states: [tired], plain: false, valence: neg}
  # --- hungry ---
  - {id: S53, utterance: "My stomach's been growling all afternoon.", cues: "", act: statement, states: [hungry], plain: false, valence: neg}
  - {id: S54, utterance: "Is dinner almost ready? I'm famished.", cues: "Hovers near the stove.", act: question, states: [hungry], plain: false, valence: neg}
  - {id: S55, utterance: "", cues: "Keeps opening the fridge, peering in and closing it again; his stomach rumbles audibly.", act: statement, states: [hungry], plain: false, valence: neg}
  - {id: S56, utterance: "I skipped lunch, I could eat a horse right now.", cues: "Laughs.", act: statement, states: [hungry], plain: false, valence: neu}
  - {id: S57, utterance: "That smells incredible, and I'm ravenous!", cues: "Inhales deeply over the pot.", act: statement, states: [hungry], plain: false, valence: pos}
  - {id: S58, utterance: "Hi! I'm a bit peckish.", cues: "Rafael eyes the fruit bowl.", act: greeting, states: [hungry], plain: false, valence: neu}
  # --- thirsty ---
  - {id: S59, utterance: "I'm parched after that run.", cues: "Sweat on his brow, breathing hard.", act: statement, states: [thirsty], plain: false, valence: neg}
  - {id: S60, utterance: "", cues: "Gulps down a whole glass of water and immediately refills it.", act: statement, states: [thirsty], plain: false, valence: neg}
  - {id: S61, utterance: "I haven't had a drop to drink since noon and it's boiling out there.", cues: "Fans herself with a takeaway menu.", act: statement, states: [thirsty], plain: false, valence: neg}
  - {id: S62, utterance: "Is there any lemonade left? I'm gasping.", cues: "", act: question, states: [thirsty], plain: false, valence: neg}
  - {id: S63, utterance: "Thanks for the tea, I was dying of thirst.", cues: "Drains the cup in one go.", act: thanks, states: [thirsty], plain: false, valence: pos}
  - {id: S64, utterance: "So thirsty. Those salty crisps did it.", cues: "Smacks her lips.", act: statement, states: [thirsty], plain: false, valence: neg}
  # --- cold ---
  - {id: S65, utterance: "Brr, it's freezing in here.", cues: "Rubs her arms.", act: statement, states: [cold], plain: false, valence: neg}
  - {id: S66, utterance: "", cues: "Comes in stamping snow off his boots, teeth chattering, fingers red.", act: statement, states: [cold], plain: false, valence: neg}
  - {id: S67, utterance: "My hands are like ice.", cues: "", act: statement, states: [cold], plain: false, valence: neg}
  - {id: S68, utterance: "Morning. Is the heating broken? I'm frozen.", cues: "Wrapped in a duvet.", act: greeting, states: [cold], plain: false, valence: neg}
  - {id: S69, utterance: "I can't feel my toes after that bus stop, and I haven't eaten all day.", cues: "", act: statement, states: [cold, hungry], plain: false, valence: neg}
  - {id: S70, utterance: "Bye for now, I'm chilled to the bone, off to have a hot bath.", cues: "", act: farewell, states: [cold], plain: false, valence: neg}
  - {id: S71, utterance: "Hi.", cues: "Shivering, hugging herself, lips slightly blue.", act: greeting, states: [cold], plain: false, valence: neg}
  # --- unwell ---
  - {id: S72, utterance: "I think I'm coming down with something.", cues: "Sniffles.", act: statement, states: [unwell], plain: false, valence: neg}
  - {id: S73, utterance: "", cues: "Clutches his stomach, pale and sweating, and sits down slowly.", act: statement, states: [unwell], plain: false, valence: neg}
  - {id: S74, utterance: "My head is pounding and I feel queasy.", cues: "", act: statement, states: [unwell], plain: false, valence: neg}
  - {id: S75, utterance: "I've been throwing up since midnight and haven't slept a wink.", cues: "Voice hoarse.", act: statement, states: [unwell, tired], plain: false, valence: neg}
  - {id: S76, utterance: "Goodnight, I feel a bit under the weather.", cues: "", act: farewell, states: [unwell], plain: false, valence: neg}
  - {id: S77, utterance: "Is it normal to feel this dizzy after the flu jab?", cues: "Grips the edge of the table.", act: question, states: [unwell], plain: false, valence: neg}
  - {id: S78, utterance: "Thanks for the soup, my throat is killing me.", cues: "Coughs into her elbow.", act: thanks, states: [unwell], plain: false, valence: neg}
  # --- relieved ---
  - {id: S79, utterance: "Phew, the test came back negative.", cues: "Exhales and lets her shoulders drop.", act: statement, states: [relieved], plain: false, valence: pos}
  - {id: S80, utterance: "Oh thank goodness, I found the passport.", cues: "Sinks into the chair, clutching it.", act: statement, states: [relieved], plain: false, valence: pos}
  - {id: S81, utterance: "", cues: "Hangs up the phone, closes his eyes and lets out a long breath, smiling.", act: statement, states: [relieved], plain: false, valence: pos}
  - {id: S82, utterance: "What a weight off my mind, Grandpa's surgery went fine.", cues: "", act: statement, states: [relieved], plain: false, valence: pos}
  - {id: S83, utterance: "Thank you, thank you, I thought the cake was ruined!", cues: "Laughs shakily.", act: thanks, states: [relieved], plain: false, valence: pos}
  - {id: S84, utterance: "The kids got home safe, what a relief.", cues: "Aiyana puts her phone face down on the table.", act: statement, states: [relieved], plain: false, valence: pos}
  # --- hard negatives: state words used figuratively or not about the body ---
  - {id: S85, utterance: "I'm so tired of waiting for the landlord to call back.", cues: "Drums her fingers on the counter.", act: statement, states: [], plain: false, valence: neg}
  - {id: S86, utterance: "We got a pretty cold reception at the in-laws'.", cues: "", act: statement, states: [], plain: false, valence: neg}
  - {id: S87, utterance: "I'm sick of doing everyone's laundry.", cues: "Tosses the basket down.", act: statement, states: [], plain: false, valence: neg}
  - {id: S88, utterance: "This soup has gone cold, can you warm it up?", cues: "", act: request, states: [], plain: true, valence: neu}
  - {id: S89, utterance: "Honestly, I'm hungry for a new challenge at work.", cues: "Scrolls through job listings, eyes bright.", act: statement, states: [], plain: false, valence: pos}
  - {id: S90, utterance: "Bit of a cold snap coming, Dev, take your coat.", cues: "Hands her son his scarf.", act: request, states: [], plain: true, valence: neu}
