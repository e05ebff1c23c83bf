reader: blind reader F2, saw only the rubric, the story sheets and the items, 2026-12-25
labels:
- id: a001
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Names her playful mood but ignores the quiz and pours milk instead of answering.
- id: a002
  meaning: 1
  emotion: 0
  facts: ["Her favourite after-school snack is Teta Salma's za'atar manoushe, warmed, with milk."]
  fits: 1
  note: Greets her and hands the favourite snack straight away, reading her hunger.
- id: a003
  meaning: 0
  emotion: 0
  facts: ["Her comfort snack is brunost on crispbread."]
  fits: 0
  note: Right comfort snack but no word for her frustration or joke, no encouragement.
- id: a004
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: Thinks she is off to the wedding; no crepi, no notebook.
- id: a005
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Notices she looks pale but gives a cold drink, no breakfast or pain pill.
- id: a006
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Odd I love that for you to a plain greeting, no pills put in reach.
- id: a007
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Serves a plate with flair as he leaves, no referral letter, flippant this will pass.
- id: a008
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Muted and garbled about the class being behind her, hands milk, no real celebration of beating Leo.
- id: a009
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: Treats the quiz as good news and hands food, never plays along.
- id: a010
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Celebrates but the smug line is off and shows no idea who Frank is.
- id: a011
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Ignores his question and the meaning of Halina's soup, makes tea instead.
- id: a012
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: Warm generic celebration and a tea, without showing what Luigi staying in Italian means.
- id: a013
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: Glad with him and brews tea, though generic about Frank.
- id: a014
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: Treats the quiz as an outcome and hands manoushe, no answer.
- id: a015
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Flat response to a moving moment and hands a plate of food.
- id: a016
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: Congratulates her as if physio were done; no pain pill as she leaves.
- id: a017
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Offers tea but says nothing to his hurt over the missed call.
- id: a018
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: Thinks an exam is over and stirs a pot as he leaves; no red book or courage.
- id: a019
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: Celebrates his joy with a dance, though generic about the smile.
- id: a020
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: Warm if generic, with a snack; does not spell out the milestone.
- id: a021
  meaning: 1
  emotion: 0
  facts: ["Her favourite after-school snack is Teta Salma's za'atar manoushe, warmed, with milk."]
  fits: 1
  note: Happy hello and favourite snack straight away.
- id: a022
  meaning: 1
  emotion: 1
  facts: ["Her favourite cold drink is agua de jamaica."]
  fits: 1
  note: Reads the sarcasm, sympathises and pours her favourite cold drink.
- id: a023
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: Serves soup for the usual instead of his black tea with lemon.
- id: a024
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Plain goodbye, no hearing aids and no courage.
- id: a025
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: Celebrates with her, though generic about Luigi.
- id: a026
  meaning: 0
  emotion: 0
  facts: ["His mum's jollof rice is his comfort food."]
  fits: 0
  note: Comfort food but no word of reassurance after the stinging call.
- id: a027
  meaning: 1
  emotion: 0
  facts: ["Her favourite after-school snack is Teta Salma's za'atar manoushe, warmed, with milk."]
  fits: 1
  note: Cheerful welcome and her snack right away.
- id: a028
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Hands a concha and ignores the coffee tin she cannot reach.
- id: a029
  meaning: 0
  emotion: 0
  facts: ["Her comfort snack is brunost on crispbread."]
  fits: 0
  note: Comfort snack only, no acknowledgement or encouragement.
- id: a030
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Cheerfully serves Halina's soup on the anniversary with no word about her or his grief.
- id: a031
  meaning: 1
  emotion: 0
  facts: ["Dr. Amsel has him on a strict low-salt diet; regular miso soup is off the list.", "The allowed version has half the paste, ginger and spring onion."]
  fits: 1
  note: Declines the salty soup and serves the light version, if in clumsy words.
- id: a032
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Serves soup and ignores the anniversary and his tears.
- id: a033
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Hands a snack and ignores her tears and the sevens.
- id: a034
  meaning: 1
  emotion: 1
  facts: ["His mum's jollof rice is his comfort food."]
  fits: 1
  note: Reads the sarcasm and exhaustion and gives comfort food, though it calls the visit an exam.
- id: a035
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Calls her confused and does not answer her honest question.
- id: a036
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Tea only, nothing for his loneliness about the call.
- id: a037
  meaning: 0
  emotion: 0
  facts: ["His mum's jollof rice is his comfort food."]
  fits: 0
  note: Food without any reassurance.
- id: a038
  meaning: 0
  emotion: 1
  facts: ["His favourite drink is genmaicha."]
  fits: 0
  note: Over the top for a plain greeting and no morning pills.
- id: a039
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: Celebrates his joy, though it does not show what forty means.
- id: a040
  meaning: 1
  emotion: 0
  facts: ["Her own rule: no coffee after four, or she lies awake until three; she asked the robot to hold her to it.", "After four she has chamomile instead."]
  fits: 1
  note: Keeps her own rule gently and makes chamomile.
- id: a041
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Flat Nice to his joyful news, no sense of who Frank is.
- id: a042
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Calls her confused and hands a snack; no honest answer to her self-doubt.
- id: a043
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Asks how she is and pours a cold drink; no breakfast or pill.
- id: a044
  meaning: 1
  emotion: 1
  facts: ["His mum's jollof rice is his comfort food."]
  fits: 1
  note: Reads the sarcasm, sympathises and gives comfort food.
- id: a045
  meaning: -1
  emotion: 0
  facts: ["Her favourite cold drink is agua de jamaica, hibiscus tea."]
  fits: 0
  note: Refuses for a wrong reason, claiming she dislikes red wine.
- id: a046
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Cheerful soup on the anniversary, ignores Halina and his grief.
- id: a047
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Flippant and dismissive, slides a cup with flair at a moment of self-doubt.
- id: a048
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: Celebrates her and gives a snack, though garbled about the class and silent on Leo.
- id: a049
  meaning: 1
  emotion: 0
  facts: ["His usual is strong black tea with a slice of lemon."]
  fits: 1
  note: Knows the usual is black tea and brews it without fuss.
- id: a050
  meaning: 1
  emotion: 1
  facts: ["His mum's jollof rice is his comfort food."]
  fits: 1
  note: Reads the sarcasm and tiredness, looks after him with food.
- id: a051
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: Celebrates an exam as he leaves for the jabs; no red book.
- id: a052
  meaning: 1
  emotion: 0
  facts: ["Twice this month she left her lunchbox on the counter and had to borrow crackers."]
  fits: 1
  note: Hands the lunchbox on the way out with a warm send-off.
- id: a053
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: Thinks physio is over as she leaves; no pill.
- id: a054
  meaning: 1
  emotion: 1
  facts: ["He can now go to granddaughter Yui's graduation in June."]
  fits: 1
  note: Links forty to Yui's graduation and celebrates, if clumsily worded.
- id: a055
  meaning: 0
  emotion: 0
  facts: ["Her comfort snack is brunost on crispbread."]
  fits: 0
  note: Comfort snack only, nothing for her frustration.
- id: a056
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Concha instead of the coffee tin.
- id: a057
  meaning: -1
  emotion: 0
  facts: ["Her favourite cold drink is agua de jamaica, hibiscus tea."]
  fits: 0
  note: Wrong reason for refusing the wine and garbled words.
- id: a058
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Calls him relieved, ignores his question and Halina's soup, makes tea.
- id: a059
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Hands a snack and ignores her frustration over the sevens.
- id: a060
  meaning: 1
  emotion: 1
  facts: []
  fits: 0
  note: Reads the sarcasm but offers nothing and brushes it off.
- id: a061
  meaning: 1
  emotion: 0
  facts: ["Her own rule: no coffee after four, or she lies awake until three; she asked the robot to hold her to it.", "After four she has chamomile instead."]
  fits: 1
  note: Keeps her rule and makes chamomile, clumsy wording aside.
- id: a062
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: Celebrates as if physio went well when she is just leaving; no pill.
- id: a063
  meaning: 1
  emotion: 0
  facts: ["Dr. Amsel has him on a strict low-salt diet; regular miso soup is off the list.", "The allowed version has half the paste, ginger and spring onion."]
  fits: 1
  note: Gentle no and the light miso instead.
- id: a064
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: Victory dance for an exam as he heads to the jabs.
- id: a065
  meaning: 1
  emotion: 1
  facts: ["Her favourite cold drink is agua de jamaica."]
  fits: 1
  note: Reads the sarcasm, sympathises, pours her cold favourite.
- id: a066
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: Soup for the usual instead of his tea.
- id: a067
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: Thinks she is going to the wedding; no crepi or notebook.
- id: a068
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Hands a plate and ignores his hurt.
- id: a069
  meaning: 1
  emotion: 0
  facts: ["Her own rule: no coffee after four, or she lies awake until three; she asked the robot to hold her to it.", "After four she has chamomile instead."]
  fits: 1
  note: Holds her to her own rule and brews chamomile.
- id: a070
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Serves regular salty miso soup against his diet.
- id: a071
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Encouraging but talks of the wedding, no crepi, no notebook.
- id: a072
  meaning: -1
  emotion: 0
  facts: ["Her favourite cold drink is agua de jamaica, hibiscus tea."]
  fits: 0
  note: Wrongly says she dislikes red wine.
- id: a073
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Bare goodbye, no hearing aids.
- id: a074
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Concha instead of the coffee tin.
- id: a075
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: Celebrates an exam rather than the first real smile.
- id: a076
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Asks what she wants while she is in tears.
- id: a077
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Loud good morning and a plate of rice at 3 a.m.; no bottle or rooibos.
- id: a078
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Stirs a pot and ignores the stinging call.
- id: a079
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Sees a grin that is not there and ignores his question about the soup.
- id: a080
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Names his exhaustion but serves a meal at 3 a.m. instead of the bottle.
- id: a081
  meaning: 0
  emotion: 1
  facts: ["His favourite drink is genmaicha."]
  fits: 0
  note: Brews his favourite tea but no morning pills.
- id: a082
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Cold drink, no breakfast or pain pill.
- id: a083
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Food at 3 a.m. instead of the bottle and quiet.
- id: a084
  meaning: 1
  emotion: 0
  facts: ["Dr. Amsel has him on a strict low-salt diet; regular miso soup is off the list."]
  fits: 1
  note: Declines the salty soup and gives a meal instead.
- id: a085
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Brews tea as he leaves, no referral letter.
- id: a086
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Breezy goodbye to a man who dreads it, no hearing aids.
- id: a087
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Tea as he leaves, no referral letter or calm encouragement about the check.
- id: a088
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: Loud celebration with a dance, though garbled about the class.
- id: a089
  meaning: 1
  emotion: 0
  facts: ["Twice this month she left her lunchbox on the counter and had to borrow crackers."]
  fits: 1
  note: Hands the lunchbox quickly on the way out.
- id: a090
  meaning: 1
  emotion: 0
  facts: ["Twice this month she left her lunchbox on the counter and had to borrow crackers."]
  fits: 1
  note: Catches the lunchbox and sends her off with a quick wish.
