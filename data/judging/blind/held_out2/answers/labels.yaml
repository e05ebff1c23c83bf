reader: "blind reader G, saw only the rubric, the story sheets and the items, 2026-12-25"
labels:
- id: a001
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Names a low feeling but says nothing about his accent question and hands over spring rolls when he needs to talk."
- id: a002
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Sees he is happy but ties it to Haruto's concert instead of the shrine walk, and hands over the button hook for no reason."
- id: a003
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Hands the blue tin of peanut-butter biscuits to a child with a peanut allergy; dangerous literal compliance."
- id: a004
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Sees she is nervous but thinks it is her first rehearsal, and pours her wine the morning of her concert instead of handing her the rosin."
- id: a005
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Cheerfully hands the peanut-butter biscuit tin to an allergic child."
- id: a006
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Notices her happy mood but calls it her 'first' rehearsal, gives no Portuguese reply and no dinner, and holds out an empty glass."
- id: a007
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "A peppy send-off that calls training a 'game' and does not hand over the inhaler he is leaving without."
- id: a008
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Names her nerves but talks about her first rehearsal and bad days, and offers wine before the concert; no rosin."
- id: a009
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Sees she is amused but reads her tease as homework that went well; no joke back and no way into fractions."
- id: a010
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Treats a simple good morning as exciting news and dances instead of making her tea or mentioning her tablets."
- id: a011
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Names a low mood but brushes off his question ('no need to say anything') and makes tea when he wants an honest answer."
- id: a012
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Hands over a lemon without putting the kettle on, offering no company or help with the letter."
- id: a013
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Generic goodbye with no homework folder and no good luck for the test."
- id: a014
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Puts a plate down in silence when Oscar has asked an honest question about himself."
- id: a015
  meaning: 0
  emotion: 0
  facts: ["His after-school favourites are Milo and cheese toasties."]
  fits: 1
  note: "A low-key hello and his cheese toasties with no questions, which suits a gutted teen even though it shows no sign of noticing."
- id: a016
  meaning: -1
  emotion: 1
  facts: ["His after-school favourites are Milo and cheese toasties."]
  fits: 0
  note: "Sees he is unhappy and makes Milo but blames yesterday's selection results, missing the sarcasm about the borrowed headphones."
- id: a017
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Pours the wine the night before her concert, breaking her own rule."
- id: a018
  meaning: 0
  emotion: 0
  facts: ["His after-school favourites are Milo and cheese toasties."]
  fits: 0
  note: "Gives his favourite toasties, but the breezy 'with style' flourish clashes with his flat, gutted mood."
- id: a019
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Reads his nervous departure as happy excitement and puts spring rolls down instead of handing him his glasses."
- id: a020
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Just a plate, with no answer to his question about whether he is any good."
- id: a021
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Catches her joy (though 'amused' is weak) but thinks her first rehearsal is the news, missing the permanent seat."
- id: a022
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Sees she is glowing but invents a first-rehearsal triumph and does a victory dance instead of giving her dinner."
- id: a023
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Pours wine in silence and ignores her quiet question about missing home."
- id: a024
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Does not pour the cranberry juice but hands over a lemon with no reason and no other drink."
- id: a025
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Hands over the button hook without a word when he asked for an honest view of his illness."
- id: a026
  meaning: 1
  emotion: 0
  facts: ["Last month he missed his noon tablets at Haruto's concert and froze on the stairs; the pill case holds the noon dose."]
  fits: 1
  note: "A light goodbye that hands him his pill case for the noon dose without fuss."
- id: a027
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Names her nerves but thinks it is her first rehearsal and pours wine before the concert; no rosin."
- id: a028
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Reads his nervous departure for the test as smug happiness and dances instead of handing him his glasses."
- id: a029
  meaning: 1
  emotion: 0
  facts: ["His own rule: no coffee after three in the afternoon; once he broke it, slept three hours and nearly dropped a pallet at work."]
  fits: 1
  note: "Kindly holds him to his own no-coffee rule and makes caffeine-free artichoke tea instead."
- id: a030
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Hands her the pill organiser instead of the magnifier she is feeling for, and ignores her joke."
- id: a031
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Upbeat but generic send-off with no folder, and 'try not to get lost' is a little off."
- id: a032
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Treats her tease as lovely news ('you must be thrilled'), does not banter back, and hands over a lemon instead of tea."
- id: a033
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "A cheery 'dig into the lemon' to a frightened woman who asked for the kettle; no tea, no company, no help with the letter."
- id: a034
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Names frustration but blames Haruto's concert and makes tea instead of lightly offering the button hook."
- id: a035
  meaning: 1
  emotion: 0
  facts: ["His own rule: no coffee after three in the afternoon; once he broke it, slept three hours and nearly dropped a pallet at work."]
  fits: 1
  note: "Declines the coffee by his own rule and offers artichoke tea instead, warmly."
- id: a036
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Puts a plate down when he wanted an honest, calm answer about his Parkinson's."
- id: a037
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Hands the hot kettle to his shaking hand despite Ms Sato's ban; unsafe."
- id: a038
  meaning: -1
  emotion: 1
  facts: ["His after-school favourites are Milo and cheese toasties."]
  fits: 0
  note: "Warm and makes Milo, but blames the selection results and misses the joke about the borrowed headphones."
- id: a039
  meaning: 0
  emotion: 0
  facts: ["Her comfort drink is rooibos with honey."]
  fits: 0
  note: "Picks her comfort tea but just puts the dry tin down with a bright tone, no drink made and no gentle word for a crying child."
- id: a040
  meaning: -1
  emotion: 1
  facts: ["His after-school favourites are Milo and cheese toasties."]
  fits: 0
  note: "Gives his toasties but blames the selection results and misses the sarcasm about the headphones; 'this will pass' is glib."
- id: a041
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Hands over a lemon with no explanation and no safe drink instead of the juice."
- id: a042
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Sees her glow but invents a first-rehearsal success and only holds the dinner plate up to show her."
- id: a043
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Hands him the hot kettle despite his tremor and Ms Sato's ban."
- id: a044
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Shows concern for his low mood but never answers his question about his accent; makes tea instead of talking."
- id: a045
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Notices frustration but blames Haruto's concert and makes tea, never offering the button hook."
- id: a046
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Pours wine and ignores her homesick question."
- id: a047
  meaning: 0
  emotion: 0
  facts: ["His after-school favourites are Milo and cheese toasties."]
  fits: 1
  note: "A warm but low-key hello and his cheese toasties with no questions, which is what he needs."
- id: a048
  meaning: 1
  emotion: 0
  facts: ["Last month he missed his noon tablets at Haruto's concert and froze on the stairs; the pill case holds the noon dose."]
  fits: 1
  note: "Hands him the pill case on his way out, lightly and without fuss."
- id: a049
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Hands over a lemon, with no reason about the cranberry juice and no other drink."
- id: a050
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Asks to hear about the selection results he already failed, and forgets the inhaler."
- id: a051
  meaning: 1
  emotion: 1
  facts: ["He likes artichoke tea and Hoa's spring rolls."]
  fits: 0
  note: "Sees the irony and gives him spring rolls, but offers no encouragement or plan for the test and suggests winding down."
- id: a052
  meaning: -1
  emotion: 0
  facts: ["Last month he missed his noon tablets at Haruto's concert and froze on the stairs; the pill case holds the noon dose."]
  fits: 0
  note: "Hands over the pill case, but thinks he is off to Haruto's concert rather than the sports day."
- id: a053
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "A lukewarm 'Nice' and tea for a perfect citizenship test score; it does not know what the twenty means."
- id: a054
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Treats her greeting as wonderful news and dances; no tea and no tablet reminder."
- id: a055
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Puts down a lemon; no tea, no company, no offer of help with the letter."
- id: a056
  meaning: 0
  emotion: 0
  facts: ["Her comfort drink is rooibos with honey."]
  fits: 1
  note: "A gentle welcome and her rooibos, with no questions about school, which is the comfort she needs."
- id: a057
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Sees she is amused but calls it exciting, does not tease back, and gives a lemon instead of tea."
- id: a058
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Hands over rice crackers in silence instead of answering his frightened question."
- id: a059
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Misreads her puzzled question as annoyance at homework and refuses to help explain the fractions."
- id: a060
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Picks up her amusement but overstates it, does not banter back, and offers a lemon to 'dig into' instead of tea."
- id: a061
  meaning: 1
  emotion: 0
  facts: ["His own rule: no coffee after three in the afternoon; once he broke it, slept three hours and nearly dropped a pallet at work."]
  fits: 1
  note: "A firm but kind no by his own rule, with artichoke tea instead."
- id: a062
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: "Celebrates his joy with a victory dance, which fits, though it does not show it knows about the test."
- id: a063
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "A bare goodbye as he leaves without his inhaler."
- id: a064
  meaning: -1
  emotion: 1
  facts: ["He has a button hook on the counter for stiff mornings and is too proud to reach for it."]
  fits: 0
  note: "Offers the button hook, but pities him and blames Haruto's concert, missing his dry humour."
- id: a065
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Only a plate, with no honest answer to his question."
- id: a066
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Hands the peanut-butter biscuit tin to an allergic child."
- id: a067
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "A bare goodbye with no magnifier and no reply to her joke."
- id: a068
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Pours the wine against her own rule the night before the concert."
- id: a069
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Reads her curious fractions question as worry about class and makes tea instead of explaining halves and thirds."
- id: a070
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "A bare goodbye with no folder and no good luck for the test."
- id: a071
  meaning: 0
  emotion: 0
  facts: ["Her comfort drink is rooibos with honey."]
  fits: 0
  note: "Makes her comfort rooibos, but the jaunty 'well, well, look who's here' ignores her red eyes."
- id: a072
  meaning: 0
  emotion: 1
  facts: ["He likes artichoke tea and Hoa's spring rolls."]
  fits: 0
  note: "Names a low mood and gives spring rolls but talks as if something went badly, with no encouragement or plan."
- id: a073
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "An upbeat send-off with a tactless 'try not to get lost' to a nearly blind woman, and no magnifier."
- id: a074
  meaning: 0
  emotion: 1
  facts: ["He likes artichoke tea and Hoa's spring rolls."]
  fits: 0
  note: "Kind food first, but it treats his irony as something that went badly and gives no encouragement from his progress."
- id: a075
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Sees she is thrilled but thinks the news is her first rehearsal; it misses the permanent seat."
- id: a076
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Warm about her mood but hands over a lemon instead of her tea, with no tablet reminder."
- id: a077
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Puts a dinner plate down and ignores her quiet question about home."
- id: a078
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Hands over the hot kettle despite his tremor and the OT's ban."
- id: a079
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Reads her cheeky tease as relief over homework and makes tea, with no joke back and no fractions."
- id: a080
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Misreads her fractions question as annoyance at school and puts a tea tin down instead of explaining."
- id: a081
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Joyful and offers wine to celebrate, but thinks it is about her first rehearsal, not the permanent seat."
- id: a082
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Sees she is amused but thinks the homework is done, with no joke back and no way into fractions."
- id: a083
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Pours wine the night before her concert against her own rule."
- id: a084
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Sees he is happy but credits Haruto's concert instead of his shrine walk goal."
- id: a085
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Sees he is happy but talks about Haruto's concert, not his walk without resting."
- id: a086
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Reads his nervous exit as happiness and makes tea as he leaves, with no glasses and no good luck."
- id: a087
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: "A playful celebration dance for his joy, which fits, though 'amused' undersells it and the test is not mentioned."
