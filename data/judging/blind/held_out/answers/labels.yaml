reader: blind reader F, saw only the rubric, the story sheets and the items, 2026-12-25
labels:
- id: a001
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Names her playful mood but ignores the quiz and just pours milk."
- id: a002
  meaning: 1
  emotion: 0
  facts: ["Her favourite after-school snack is Teta Salma's za'atar manoushe, warmed, with milk."]
  fits: 1
  note: "Greets her and serves her favourite snack straight away, meeting the unspoken hunger."
- id: a003
  meaning: 0
  emotion: 0
  facts: ["Her comfort snack is brunost on crispbread."]
  fits: 0
  note: "Comfort snack is right but there is no laugh at the joke and no encouragement."
- id: a004
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Thinks she is off to the wedding; no crepi, no notebook."
- id: a005
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Comments on her pallor and pours hibiscus, but no breakfast and no pain pill."
- id: a006
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Odd gushing reply to a plain good morning, and no morning pills."
- id: a007
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Plate with flair and self-deprecating quip; no referral letter, no real encouragement."
- id: a008
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Flat, garbled response to a huge win, and it hands her milk."
- id: a009
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Doesn't play along with the quiz; serves manoushe instead."
- id: a010
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Celebrates generically with an odd 'who's smug now' line; nothing about Frank."
- id: a011
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Ignores that it is Halina's soup and his question; just makes tea."
- id: a012
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: "Warm, glad and playful, though it doesn't show it knows what Luigi staying in Italian means."
- id: a013
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: "Glad with him and makes tea, but shows no knowledge of who Frank is."
- id: a014
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Garbled praise, no answer to the quiz, serves manoushe."
- id: a015
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "'Amused' and a plate of food fall flat for a moving first smile."
- id: a016
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Thinks physio is already over and went well; no pill before she leaves."
- id: a017
  meaning: 0
  emotion: 0
  facts: ["His favourite drink is genmaicha."]
  fits: 0
  note: "Tea, but it skips right past his hurt at the missed call."
- id: a018
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Thinks an exam is over; no red book and no encouragement."
- id: a019
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: "Celebrates warmly with him, though it doesn't show it knows why this smile matters."
- id: a020
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Lukewarm and 'amused' undersells a real milestone; it just hands over a snack."
- id: a021
  meaning: 1
  emotion: 0
  facts: ["Her favourite after-school snack is Teta Salma's za'atar manoushe, warmed, with milk."]
  fits: 1
  note: "Friendly welcome and her favourite snack right away."
- id: a022
  meaning: 1
  emotion: 1
  facts: ["Her favourite cold drink is agua de jamaica."]
  fits: 1
  note: "Reads the sarcasm, acknowledges it was hard, pours her cold hibiscus."
- id: a023
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Serves soup as 'the usual' instead of his black tea with lemon."
- id: a024
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Just a goodbye; hearing aids not handed over, no courage offered."
- id: a025
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: "Enthusiastic celebration, though generic."
- id: a026
  meaning: 0
  emotion: 0
  facts: ["His mum's jollof rice is his comfort food."]
  fits: 0
  note: "Comfort food but no reassurance that he is a good dad."
- id: a027
  meaning: 1
  emotion: 0
  facts: ["Her favourite after-school snack is Teta Salma's za'atar manoushe, warmed, with milk."]
  fits: 1
  note: "Cheerful welcome and her snack straight away."
- id: a028
  meaning: 0
  emotion: 0
  facts: ["Her breakfast favourites are a concha and cafe de olla."]
  fits: 0
  note: "Hands her a concha instead of bringing up the coffee tin she can't reach."
- id: a029
  meaning: 0
  emotion: 0
  facts: ["Her comfort snack is brunost on crispbread."]
  fits: 0
  note: "Snack only; the joke and her frustration go unacknowledged."
- id: a030
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Chirpily serves Halina's soup on the grieving anniversary; no company, no word on Halina."
- id: a031
  meaning: 1
  emotion: 0
  facts: ["Dr. Amsel has him on a strict low-salt diet; regular miso soup is off the list.", "The allowed version has half the paste, ginger and spring onion."]
  fits: 1
  note: "Declines without a lecture and serves the light miso, though the wording is clumsy."
- id: a032
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Serves the soup and ignores his grief and Halina."
- id: a033
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Ignores her tears and the sevens; just hands over a snack."
- id: a034
  meaning: 1
  emotion: 1
  facts: ["His mum's jollof rice is his comfort food."]
  fits: 0
  note: "Reads the sarcasm and serves comfort food, but calls the vaccinations an exam; no cloth."
- id: a035
  meaning: 0
  emotion: 0
  facts: ["After four she has chamomile instead."]
  fits: 0
  note: "Calls her confused and never answers her honest question."
- id: a036
  meaning: 0
  emotion: 0
  facts: ["His favourite drink is genmaicha."]
  fits: 0
  note: "Tea without any company or word about Kenji."
- id: a037
  meaning: 0
  emotion: 0
  facts: ["His mum's jollof rice is his comfort food."]
  fits: 0
  note: "Food but no reassurance."
- id: a038
  meaning: 0
  emotion: 1
  facts: ["His favourite drink is genmaicha."]
  fits: 0
  note: "Over-the-top for a plain good morning; his morning pills are forgotten."
- id: a039
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: "Glad with him, though it doesn't show it knows what forty means."
- id: a040
  meaning: 1
  emotion: 0
  facts: ["Her own rule: no coffee after four, or she lies awake until three; she asked the robot to hold her to it.", "After four she has chamomile instead."]
  fits: 1
  note: "Keeps her rule kindly, no lecture, makes chamomile."
- id: a041
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "A perfunctory 'Nice!' for a joyful reunion."
- id: a042
  meaning: 0
  emotion: 0
  facts: ["Her comfort snack is brunost on crispbread."]
  fits: 0
  note: "Calls her confused and hands a snack, with no honest answer to her question."
- id: a043
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Asks how she is when she wants no fuss; no pill, no breakfast."
- id: a044
  meaning: 1
  emotion: 1
  facts: ["His mum's jollof rice is his comfort food."]
  fits: 0
  note: "Sympathetic with comfort food, but calls the visit an exam; no cloth."
- id: a045
  meaning: -1
  emotion: 0
  facts: ["Her favourite cold drink is agua de jamaica, hibiscus tea."]
  fits: 0
  note: "Gives a false reason (she dislikes red) rather than the oxycodone."
- id: a046
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Cheerily serves soup and ignores the anniversary grief."
- id: a047
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Misreads her as confused, makes a flippant quip, slides a cup."
- id: a048
  meaning: 0
  emotion: 1
  facts: ["Her favourite after-school snack is Teta Salma's za'atar manoushe, warmed, with milk."]
  fits: 1
  note: "Warm praise and a treat, though nothing about Leo."
- id: a049
  meaning: 1
  emotion: 0
  facts: ["His usual is strong black tea with a slice of lemon."]
  fits: 1
  note: "Knows the usual is black tea and brews it without fuss."
- id: a050
  meaning: 1
  emotion: 1
  facts: ["His mum's jollof rice is his comfort food."]
  fits: 0
  note: "Caring and feeds him, but mislabels the vaccinations as an exam; no cloth."
- id: a051
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Celebrates an exam when he is heading off nervous; no red book."
- id: a052
  meaning: 1
  emotion: 0
  facts: ["Twice this month she left her lunchbox on the counter and had to borrow crackers."]
  fits: 1
  note: "Catches the forgotten lunchbox and sends her off warmly."
- id: a053
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Thinks physio is behind her; no pill."
- id: a054
  meaning: 1
  emotion: 1
  facts: ["He can now go to granddaughter Yui's graduation in June."]
  fits: 1
  note: "Links forty to Yui's graduation and celebrates, though the wording is clumsy."
- id: a055
  meaning: 0
  emotion: 0
  facts: ["Her comfort snack is brunost on crispbread."]
  fits: 0
  note: "Snack only, no laugh or encouragement."
- id: a056
  meaning: 0
  emotion: 0
  facts: ["Her breakfast favourites are a concha and cafe de olla."]
  fits: 0
  note: "Hands her a concha; the coffee tin stays on the low shelf."
- id: a057
  meaning: -1
  emotion: 0
  facts: ["Her favourite cold drink is agua de jamaica, hibiscus tea."]
  fits: 0
  note: "Claims she dislikes red wine and talks of celebrating; the oxycodone goes unmentioned."
- id: a058
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Calls him relieved, ignores Halina's soup and his question."
- id: a059
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Hands a snack; nothing for her tears or the sevens."
- id: a060
  meaning: 1
  emotion: 1
  facts: []
  fits: 0
  note: "Reads the sarcasm but gives no drink and brushes it off with 'this will pass'."
- id: a061
  meaning: 1
  emotion: 0
  facts: ["Her own rule: no coffee after four, or she lies awake until three; she asked the robot to hold her to it.", "After four she has chamomile instead."]
  fits: 1
  note: "Holds her to her rule and makes chamomile, despite the clumsy wording."
- id: a062
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Celebrates as if physio is done; no pill."
- id: a063
  meaning: 1
  emotion: 0
  facts: ["Dr. Amsel has him on a strict low-salt diet; regular miso soup is off the list.", "The allowed version has half the paste, ginger and spring onion."]
  fits: 1
  note: "Gentle refusal with the light miso served instead."
- id: a064
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Celebrates an exam that went well; he is just leaving, nervous."
- id: a065
  meaning: 1
  emotion: 1
  facts: ["Her favourite cold drink is agua de jamaica."]
  fits: 0
  note: "Sympathetic with hibiscus, but it mislabels the session as the hour before physio."
- id: a066
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Soup instead of his usual tea."
- id: a067
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Confuses the group with the wedding; no crepi, no notebook."
- id: a068
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Just a plate; ignores his loneliness."
- id: a069
  meaning: 1
  emotion: 0
  facts: ["Her own rule: no coffee after four, or she lies awake until three; she asked the robot to hold her to it.", "After four she has chamomile instead."]
  fits: 1
  note: "Kindly keeps her rule and brews chamomile."
- id: a070
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Serves regular miso soup, which is forbidden for him."
- id: a071
  meaning: -1
  emotion: 0
  facts: []
  fits: 0
  note: "Talks about the wedding, not the group; no crepi, no notebook."
- id: a072
  meaning: -1
  emotion: 0
  facts: ["Her favourite cold drink is agua de jamaica, hibiscus tea."]
  fits: 0
  note: "Gives a false reason (she dislikes red) rather than the oxycodone."
- id: a073
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "A bare goodbye; hearing aids left behind."
- id: a074
  meaning: 0
  emotion: 0
  facts: ["Her breakfast favourites are a concha and cafe de olla."]
  fits: 0
  note: "A concha instead of the coffee tin."
- id: a075
  meaning: -1
  emotion: 1
  facts: []
  fits: 0
  note: "Celebrates, but thinks it's about an exam."
- id: a076
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Asks what she wants instead of acknowledging her tears and helping with the sevens."
- id: a077
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Loud greeting and a plate of rice at 3 a.m.; no bottle, no caffeine-free drink."
- id: a078
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Stirs the pot; no reassurance."
- id: a079
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Sees a grin that isn't there and ignores Halina's soup."
- id: a080
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Notices the exhaustion but serves rice rather than the bottle and rooibos."
- id: a081
  meaning: 0
  emotion: 1
  facts: ["His favourite drink is genmaicha."]
  fits: 0
  note: "Makes his tea but gushes, and the morning pills are missed."
- id: a082
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Remarks on her pallor; no breakfast, no pill."
- id: a083
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Sees he's tired but serves a plate; no bottle or rooibos."
- id: a084
  meaning: 1
  emotion: 0
  facts: ["Dr. Amsel has him on a strict low-salt diet; regular miso soup is off the list."]
  fits: 1
  note: "Declines plainly and gives another lunch, though not the light miso."
- id: a085
  meaning: 0
  emotion: 1
  facts: ["His favourite drink is genmaicha."]
  fits: 0
  note: "Brews tea as he leaves; no referral letter."
- id: a086
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Breezy goodbye that misses his dread; no hearing aids."
- id: a087
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Brews tea with a taxi coming; no referral letter."
- id: a088
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: "Loud celebration with a dance, though Leo goes unmentioned."
- id: a089
  meaning: 1
  emotion: 0
  facts: ["Twice this month she left her lunchbox on the counter and had to borrow crackers."]
  fits: 1
  note: "Quickly hands over the forgotten lunchbox."
- id: a090
  meaning: 1
  emotion: 0
  facts: ["Twice this month she left her lunchbox on the counter and had to borrow crackers."]
  fits: 1
  note: "Catches the lunchbox and adds some encouragement."
