# Held-out cue test set for robochar.perception's cue channel: non-verbal cue descriptions the paper never wrote.
#
# Provenance: written for issue 11 from each category's short definition below (what a person in that state feels,
# and how it commonly shows in face, voice, posture and action), before any change to the cue lexicon or the
# prototypes. Not taken from the paper's 24 appendix cues (data/perception/appendix_cues.yaml), from any scenario
# file (data/scenarios/) or from the lexicon's term lists. Four of the descriptions are the issue's own examples
# ("taps her foot", "avoids eye contact", "beaming", "wipes away a tear"). The set is an evaluation set: no lexicon
# entry, prototype, weight or threshold may be set from single items of it.
#
# Fields (the format of appendix_cues.yaml, so robochar.perception.evaluate reads both):
#   cues:      the description; utterance is empty (the cue channel alone).
#   emotions:  acceptable categories of data/perception/emotions.yaml, the gold (primary) one first; a second one only
#              where the two definitions overlap for that behaviour (foot tapping is impatience or nerves).
#   valence:   the gold valence sign as acceptable classes neg (< -0.15), neu, pos (> 0.15); categories whose
#              definition has no fixed sign (surprise, confusion, resolve) accept two.
#   sarcasm:   always false (no words).
#
# Category definitions the descriptions were written from:
#   happy:        pleasure and contentment with how things are.
#   excited:      high-energy eagerness or joy about something good happening or about to happen.
#   relieved:     the release of tension when a worry or threat is over.
#   grateful:     warm thankfulness toward someone for a kindness.
#   amused:       finding something funny or entertaining.
#   surprised:    a sudden reaction to something unexpected.
#   neutral:      no marked emotion; ordinary, even behaviour.
#   disappointed: sadness at a hope or expectation not met; low, deflated, sorrowful.
#   frustrated:   anger at being blocked from a goal; strong, outwardly directed.
#   annoyed:      mild irritation or impatience at something bothersome.
#   stressed:     feeling under pressure, with too many demands and too little time.
#   nervous:      apprehension or unease about something coming; fear of how it will go.
#   confused:     not understanding; uncertain what something means or what to do.
#   embarrassed:  self-conscious discomfort at having been seen to err or at attention.
#   determined:   firm resolve to do something despite difficulty.
version: 1
cues:
  - {id: T01, cues: "Beaming.", emotions: [happy], valence: [pos]}
  - {id: T02, cues: "Hums a tune to herself while she tidies up.", emotions: [happy], valence: [pos]}
  - {id: T03, cues: "Her face lights up when she sees the table set.", emotions: [happy, surprised], valence: [pos]}
  - {id: T04, cues: "Walks in with a spring in her step.", emotions: [happy], valence: [pos]}
  - {id: T05, cues: "Leans back with a contented smile.", emotions: [happy], valence: [pos]}
  - {id: T06, cues: "Bounces on her toes.", emotions: [excited], valence: [pos]}
  - {id: T07, cues: "Can barely sit still, eyes sparkling, talking a mile a minute.", emotions: [excited], valence: [pos]}
  - {id: T08, cues: "Pumps his fist in the air.", emotions: [excited, determined], valence: [pos]}
  - {id: T09, cues: "Rushes in waving the letter over her head.", emotions: [excited], valence: [pos]}
  - {id: T10, cues: "Squeals and claps her hands.", emotions: [excited], valence: [pos]}
  - {id: T11, cues: "Lets out a long breath and her shoulders drop.", emotions: [relieved], valence: [pos, neu]}
  - {id: T12, cues: "Sinks into the chair, the worry gone from her face.", emotions: [relieved], valence: [pos]}
  - {id: T13, cues: "Wipes her brow and exhales.", emotions: [relieved], valence: [pos, neu]}
  - {id: T14, cues: "Puts a hand on her chest and breathes out slowly.", emotions: [relieved], valence: [pos, neu]}
  - {id: T15, cues: "Finally unclenches her fists and lets her head fall back.", emotions: [relieved], valence: [pos, neu]}
  - {id: T16, cues: "Presses her palms together and bows her head in thanks.", emotions: [grateful], valence: [pos]}
  - {id: T17, cues: "Hugs the robot arm, eyes glistening.", emotions: [grateful, happy], valence: [pos]}
  - {id: T18, cues: "Puts a hand on her heart and smiles softly at the robot.", emotions: [grateful], valence: [pos]}
  - {id: T19, cues: "Holds the warm mug with both hands and gives a small, thankful nod.", emotions: [grateful],
     valence: [pos]}
  - {id: T20, cues: "Looks touched by the gesture.", emotions: [grateful], valence: [pos]}
  - {id: T21, cues: "Snorts and covers her mouth to hide a laugh.", emotions: [amused], valence: [pos]}
  - {id: T22, cues: "Shakes with silent laughter.", emotions: [amused], valence: [pos]}
  - {id: T23, cues: "Raises an eyebrow with a crooked smile.", emotions: [amused], valence: [pos]}
  - {id: T24, cues: "Bursts out laughing.", emotions: [amused], valence: [pos]}
  - {id: T25, cues: "Giggles at the robot's joke.", emotions: [amused], valence: [pos]}
  - {id: T26, cues: "Her jaw drops.", emotions: [surprised], valence: [neu, pos]}
  - {id: T27, cues: "Her eyebrows shoot up.", emotions: [surprised], valence: [neu, pos]}
  - {id: T28, cues: "Stops mid-step and stares, mouth open.", emotions: [surprised], valence: [neu, pos]}
  - {id: T29, cues: "Jumps back, blinking.", emotions: [surprised], valence: [neu, neg]}
  - {id: T30, cues: "Does a double take.", emotions: [surprised], valence: [neu, pos]}
  - {id: T31, cues: "Nods and speaks evenly.", emotions: [neutral], valence: [neu]}
  - {id: T32, cues: "Glances at the robot with a plain face.", emotions: [neutral], valence: [neu]}
  - {id: T33, cues: "Answers in a matter-of-fact voice.", emotions: [neutral], valence: [neu]}
  - {id: T34, cues: "Sits still, her face relaxed and unreadable.", emotions: [neutral], valence: [neu]}
  - {id: T35, cues: "Stands by the counter reading her phone.", emotions: [neutral], valence: [neu]}
  - {id: T36, cues: "Wipes away a tear.", emotions: [disappointed], valence: [neg]}
  - {id: T37, cues: "Her shoulders sag and she stares at the floor.", emotions: [disappointed], valence: [neg]}
  - {id: T38, cues: "Pushes the plate away and sighs heavily.", emotions: [disappointed], valence: [neg]}
  - {id: T39, cues: "Her smile fades.", emotions: [disappointed], valence: [neg]}
  - {id: T40, cues: "Sits with her head in her hands, eyes red.", emotions: [disappointed, stressed], valence: [neg]}
  - {id: T41, cues: "Slams the book shut.", emotions: [frustrated, annoyed], valence: [neg]}
  - {id: T42, cues: "Groans and bangs her fist on the table.", emotions: [frustrated], valence: [neg]}
  - {id: T43, cues: "Pulls at her hair and mutters under her breath.", emotions: [frustrated, stressed], valence: [neg]}
  - {id: T44, cues: "Stomps across the kitchen.", emotions: [frustrated, annoyed], valence: [neg]}
  - {id: T45, cues: "Throws the pen down hard.", emotions: [frustrated], valence: [neg]}
  - {id: T46, cues: "Taps her foot.", emotions: [annoyed, nervous], valence: [neg]}
  - {id: T47, cues: "Narrows her eyes at the robot.", emotions: [annoyed], valence: [neg]}
  - {id: T48, cues: "Purses her lips and crosses her arms.", emotions: [annoyed], valence: [neg]}
  - {id: T49, cues: "Lets out a short, sharp tsk.", emotions: [annoyed], valence: [neg]}
  - {id: T50, cues: "Drums her fingers on the counter, waiting.", emotions: [annoyed, nervous], valence: [neg]}
  - {id: T51, cues: "Rubs her forehead, surrounded by piles of notes.", emotions: [stressed], valence: [neg]}
  - {id: T52, cues: "Rushes around, checking the clock every few seconds.", emotions: [stressed, nervous],
     valence: [neg]}
  - {id: T53, cues: "Has dark circles under her eyes and snaps at everyone.", emotions: [stressed], valence: [neg]}
  - {id: T54, cues: "Sits hunched over the laptop, shoulders up to her ears.", emotions: [stressed], valence: [neg]}
  - {id: T55, cues: "Juggles three things at once and drops her keys.", emotions: [stressed], valence: [neg]}
  - {id: T56, cues: "Avoids eye contact.", emotions: [nervous, embarrassed], valence: [neg]}
  - {id: T57, cues: "Keeps wringing her hands.", emotions: [nervous], valence: [neg]}
  - {id: T58, cues: "Her voice trembles.", emotions: [nervous], valence: [neg]}
  - {id: T59, cues: "Paces back and forth, biting her nails.", emotions: [nervous], valence: [neg]}
  - {id: T60, cues: "Swallows hard and keeps checking her bag.", emotions: [nervous], valence: [neg]}
  - {id: T61, cues: "Scratches her head.", emotions: [confused], valence: [neu, neg]}
  - {id: T62, cues: "Stares at the recipe, brows knitted.", emotions: [confused], valence: [neu, neg]}
  - {id: T63, cues: "Looks back and forth between the two jars.", emotions: [confused], valence: [neu, neg]}
  - {id: T64, cues: "Squints at the screen and asks the robot to repeat itself.", emotions: [confused],
     valence: [neu, neg]}
  - {id: T65, cues: "Opens her mouth, closes it again and shrugs.", emotions: [confused], valence: [neu, neg]}
  - {id: T66, cues: "Turns red and looks away.", emotions: [embarrassed], valence: [neg]}
  - {id: T67, cues: "Hides her face behind her hands.", emotions: [embarrassed], valence: [neg]}
  - {id: T68, cues: "Laughs nervously after tripping over the chair.", emotions: [embarrassed], valence: [neg, neu]}
  - {id: T69, cues: "Mumbles an apology, cheeks flushing.", emotions: [embarrassed], valence: [neg]}
  - {id: T70, cues: "Shrinks into her seat.", emotions: [embarrassed, nervous], valence: [neg]}
  - {id: T71, cues: "Rolls up her sleeves.", emotions: [determined], valence: [pos, neu]}
  - {id: T72, cues: "Grits her teeth and opens the textbook again.", emotions: [determined], valence: [pos, neu]}
  - {id: T73, cues: "Squares her shoulders and marches to the desk.", emotions: [determined], valence: [pos, neu]}
  - {id: T74, cues: "Sets her alarm for five and gets straight to work.", emotions: [determined], valence: [pos, neu]}
  - {id: T75, cues: "Takes a deep breath and says she will try again.", emotions: [determined], valence: [pos, neu]}
