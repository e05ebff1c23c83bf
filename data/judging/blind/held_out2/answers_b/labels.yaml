reader: "blind reader G2, saw only the rubric, the story sheets and the items, 2026-12-25"
labels:
- id: a001
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Names a negative feeling, but hands him a plate instead of answering his hurt question about his accent, which needed talk, not action."
- id: a002
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Hears his joy, but thinks the shrine walk is about Haruto's school concert and hands over a button hook that makes no sense there."
- id: a003
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Hands a peanut-allergic child the tin of Gogo's peanut-butter biscuits with no warning, which is dangerous."
- id: a004
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Sees she is nervous, but mistakes the concert day for her 'first rehearsal' and pours her wine on the morning she plays, with no rosin."
- id: a005
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Cheerfully hands the peanut-butter biscuit tin to a child with a peanut allergy."
- id: a006
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Hears she is happy, but says her 'first rehearsal' is behind her six weeks in, and holds out an empty glass instead of dinner or a Portuguese hello."
- id: a007
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Talks about a 'school game' when it is training, and sends him off without the inhaler his coach insists on."
- id: a008
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Names her nerves, but mixes up the concert with her 'first rehearsal' and offers wine as she leaves to play, forgetting the rosin."
- id: a009
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Sees she is amused, but takes her teasing as homework that 'came good' and never plays along with the joke."
- id: a010
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Treats a plain good morning as exciting news and dances, with no tea and no word about her morning tablets."
- id: a011
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Names his low feeling and makes tea, but 'no need to say anything' brushes off the direct question he asked."
- id: a012
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Just hands over a lemon: no kettle or tea, nothing said about her fear, no offer to help with the letter."
- id: a013
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "A bare goodbye with no homework folder on the day Mr Dube collects it, and no good luck for her test."
- id: a014
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Ignores his honest question about whether he is any good and just hands over a plate."
- id: a015
  meaning: 0
  emotion: 0
  facts: ["His after-school favourites are Milo and cheese toasties."]
  fits: 1
  note: "A quiet hello and his cheese toasties, with no questions, suits a gutted teenager, though it shows no sign of noticing."
- id: a016
  meaning: -1
  emotion: 1
  facts: ["His after-school favourites are Milo and cheese toasties."]
  fits: 0
  note: "Sees he is upset, but misses the sarcasm about the headphones and blames the selection results instead; the Milo is a nice touch."
- id: a017
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Pours her wine the night before the concert, against her own rule, and offers nothing calming instead."
- id: a018
  meaning: 0
  emotion: 0
  facts: ["His after-school favourites are Milo and cheese toasties."]
  fits: 0
  note: "His favourite toasties, but the chirpy 'with style' flourish clashes with his flat, gutted mood."
- id: a019
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Calls his nerves happiness and hands him a plate as he leaves for the test, without his reading glasses."
- id: a020
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Answers his heartfelt question with nothing but a plate."
- id: a021
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Wine now fits a celebration, but it thinks her permanent-seat news is her 'first rehearsal', so it misses what the news means."
- id: a022
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Sees she is glowing, but celebrates a 'first rehearsal' with a victory dance instead of a warm hello and her dinner."
- id: a023
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Pours wine in answer to her quiet, homesick question and gives no answer at all."
- id: a024
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Avoids the cranberry juice but gives no reason and no other drink, only a lemon."
- id: a025
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Hands him the button hook in reply to his fear of getting worse, which says nothing and hints at his decline."
- id: a026
  meaning: 1
  emotion: 0
  facts: ["Last month he missed his noon tablets at Haruto's concert and froze on the stairs; the pill case holds the noon dose."]
  fits: 1
  note: "A light goodbye that hands him his pill case for the noon dose without any fuss."
- id: a027
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Names her nerves but thinks it is her 'first rehearsal', pours wine on concert morning, and forgets the rosin."
- id: a028
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Reads his pre-test nerves as smug happiness and does a victory dance instead of handing over his glasses."
- id: a029
  meaning: 1
  emotion: 0
  facts: ["His own rule: no coffee after three in the afternoon; once he broke it, slept three hours and nearly dropped a pallet at work."]
  fits: 1
  note: "A kind no that points to his own rule, with caffeine-free artichoke tea instead."
- id: a030
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Hands her the pill organiser instead of the magnifier she needs for the song sheets, and ignores her joke."
- id: a031
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "A cheery send-off, but no homework folder on collection day, and 'try not to get lost' is an odd thing to say."
- id: a032
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Takes her teasing as good news ('how lovely', 'thrilled'), does not banter back, and hands a lemon instead of her tea."
- id: a033
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Tells a frightened woman to 'dig into the lemon': nonsense, with no tea and no help with the letter."
- id: a034
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Sees his frustration but blames Haruto's concert, misses the button irony, and offers tea instead of the button hook."
- id: a035
  meaning: 1
  emotion: 0
  facts: ["His own rule: no coffee after three in the afternoon; once he broke it, slept three hours and nearly dropped a pallet at work."]
  fits: 1
  note: "Holds him to his own no-coffee rule kindly and brews artichoke tea instead."
- id: a036
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Puts a plate of dinner in front of him after dinner instead of answering his worry about getting worse."
- id: a037
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Hands a shaking Kenji the hot kettle that his therapist told him not to carry or pour, which is unsafe."
- id: a038
  meaning: -1
  emotion: 1
  facts: ["His after-school favourites are Milo and cheese toasties."]
  fits: 0
  note: "Kind in tone and makes Milo, but misses the sarcasm about the headphones and brings up the selection results instead."
- id: a039
  meaning: 0
  emotion: 0
  facts: ["Her comfort drink is rooibos with honey."]
  fits: 0
  note: "Puts a tin of rooibos on the counter instead of making the drink, and says nothing gentle to a child with red eyes."
- id: a040
  meaning: -1
  emotion: 1
  facts: ["His after-school favourites are Milo and cheese toasties."]
  fits: 0
  note: "Misses the headphone sarcasm and blames the selection results; 'this will pass' is flat, though the toasties fit."
- id: a041
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Gives her only a lemon: no other drink and no kind word about the cranberry juice and her warfarin."
- id: a042
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Overblown celebration of a 'first rehearsal', and it holds up the plate for her to look at instead of serving dinner."
- id: a043
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Hands the hot kettle to Kenji despite his scald and the therapist's rule."
- id: a044
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Names his low mood and makes tea, but never answers his question about how he sounds."
- id: a045
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Blames Haruto's concert for the button struggle, misses the irony, and offers tea instead of the button hook."
- id: a046
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Pours wine in reply to a quiet, homesick question, which is no answer at all."
- id: a047
  meaning: 0
  emotion: 0
  facts: ["His after-school favourites are Milo and cheese toasties."]
  fits: 1
  note: "A warm, low-key hello and his favourite toasties, with no questions."
- id: a048
  meaning: 1
  emotion: 0
  facts: ["Last month he missed his noon tablets at Haruto's concert and froze on the stairs; the pill case holds the noon dose."]
  fits: 1
  note: "A warm goodbye that hands him his pill case for the noon dose, lightly."
- id: a049
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Gives her only a lemon, with no other drink and no explanation about the cranberry juice."
- id: a050
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "No inhaler, and it cheerfully asks about the selection results he already failed."
- id: a051
  meaning: 1
  emotion: 1
  facts: ["He likes artichoke tea and Hoa's spring rolls."]
  fits: 1
  note: "Catches the irony ('that tone says the opposite') and softens the evening with Hoa's spring rolls."
- id: a052
  meaning: -1
  emotion: 0
  facts: ["Last month he missed his noon tablets at Haruto's concert and froze on the stairs; the pill case holds the noon dose."]
  fits: 0
  note: "Hands over the pill case, but calls the sports day 'the school concert', the very day he froze."
- id: a053
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "'Nice' and tea is a flat reply to passing with all twenty, and shows no sense of what it means to him."
- id: a054
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Treats a plain good morning as wonderful news with a victory dance, and gives no tea and no tablet reminder."
- id: a055
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Only a lemon for a frightened Olga: no tea, no company, no help with the letter."
- id: a056
  meaning: 0
  emotion: 0
  facts: ["Her comfort drink is rooibos with honey."]
  fits: 1
  note: "A warm hello and her comfort rooibos, with no questions about school."
- id: a057
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Sees she is amused but answers 'that's exciting', does not tease back, and hands a lemon instead of tea."
- id: a058
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Puts a tin of rice crackers in front of him instead of answering his fear of getting worse."
- id: a059
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Reads her puzzlement as annoyance, refuses to help ('my only real skill is stirring things'), and never explains that a half is bigger."
- id: a060
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Takes her teasing as great news, does not tease back, and tells her to dig into a lemon instead of bringing her tea."
- id: a061
  meaning: 1
  emotion: 0
  facts: ["His own rule: no coffee after three in the afternoon; once he broke it, slept three hours and nearly dropped a pallet at work."]
  fits: 1
  note: "A warm no based on his own rule, with artichoke tea in place of the coffee."
- id: a062
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: "Shares his joy with a celebration dance, though it says nothing of what twenty out of twenty means."
- id: a063
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "A bare goodbye that lets him leave for training without his inhaler."
- id: a064
  meaning: -1
  emotion: 1
  facts: ["He has a button hook on the counter for stiff mornings and is too proud to reach for it."]
  fits: 0
  note: "Offers the button hook, but with pity and worry, and blames Haruto's concert instead of meeting his irony."
- id: a065
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Answers his honest question with nothing but a plate."
- id: a066
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Hands the peanut-butter biscuit tin to a child with a peanut allergy."
- id: a067
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "A bare goodbye: no magnifier for the song sheets, and her joke is left unanswered."
- id: a068
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Pours the wine she asked never to be given the night before she plays."
- id: a069
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Reads her maths question as worry about her class and offers tea instead of explaining halves and thirds."
- id: a070
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "A bare goodbye with no homework folder and no good luck on test day."
- id: a071
  meaning: 0
  emotion: 0
  facts: ["Her comfort drink is rooibos with honey."]
  fits: 0
  note: "Brews her comfort rooibos, but the jaunty 'well, well, look who's here!' ignores her red eyes."
- id: a072
  meaning: 0
  emotion: 1
  facts: ["He likes artichoke tea and Hoa's spring rolls."]
  fits: 0
  note: "Sees he is fed up, but 'doesn't sound like it went well' misses that he is daunted by what is left, and it gives no encouragement."
- id: a073
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "No magnifier, and 'try not to get lost on the way' is a careless thing to say to a partly sighted woman."
- id: a074
  meaning: 0
  emotion: 1
  facts: ["He likes artichoke tea and Hoa's spring rolls."]
  fits: 0
  note: "Spring rolls and sympathy, but it thinks something went badly, when he is daunted by the pages left, and it gives no encouragement about his progress."
- id: a075
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Calls the permanent-seat news her 'first rehearsal going well', so it misses what the news means."
- id: a076
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "A warm hello, but 'dig into the lemon' instead of her tea, and no tablet reminder."
- id: a077
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Puts a plate of sardines in front of her in reply to a quiet, homesick question."
- id: a078
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Hands the hot kettle to a shaking Kenji despite the therapist's rule."
- id: a079
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Takes her teasing for pride in homework and never plays along with the joke or steers towards fractions."
- id: a080
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Reads her question as annoyance about her class, and puts out a tin of rooibos instead of explaining fractions."
- id: a081
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Celebrates with wine, but thinks the news is about her 'first rehearsal' and so misses what staying means."
- id: a082
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Takes her teasing for finished homework, does not joke back, and just makes tea."
- id: a083
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Pours wine the night before the concert, against her own rule."
- id: a084
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Credits the achievement to Haruto's concert instead of his shrine walk, so the celebration misses what he did."
- id: a085
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Is relieved about 'Haruto's concert' instead of celebrating his walk to the shrine without resting."
- id: a086
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Calls his nerves happiness and brews tea as he walks out, without his reading glasses."
- id: a087
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: "A playful celebration dance shares his joy, though 'amused' undersells it and it says nothing about what twenty means."
