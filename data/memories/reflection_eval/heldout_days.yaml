# Held-out day logs for the reflection benchmark: a second person, scored once.
#
# Written on 2026-12-25 by a helper session that had read ONLY the 20-line format header of nora_days.yaml and
# nothing else in the repository (no reflection code, tests, docs, benchmarks, or the Nora days themselves). The
# reflection code was therefore not written from, or tuned on, these days. Use this set once, to score; do not
# edit it or tune against it afterwards.
#
# Ten days (Monday to the Wednesday of the following week) of a kitchen robot living in Gothenburg, Sweden, with
# Henrik Lindqvist, 52, a marine engineer on a ferry who works one week on, one week off. Household: his wife Maja
# (a nurse), their son Elias (15) and the dog Bosse. Visitors: colleague Jonas, his mother Birgitta, his brother
# Stefan, neighbour Agnes. Each turn is as the robot perceived it (who spoke, their words, the cues it saw) and
# what it did and said. Facts are only what a careful reader would take from that day alone (pronouns resolved
# with earlier days); what the robot did or said, the containers and tools it used, one-off moods, hypotheticals
# and jokes are not facts. Someone else's preference is a fact about that person. Henrik's porridge topping
# changes on day 8 (lingonberry jam -> blueberries); that day's gold has the new one.
#
# Format:
#   person: who the robot lives with
#   days: list of
#     day: simulated day (1, 2, ...)
#     turns: list of {hour, speaker, utterance, cues?, action?, speech?, reaction?, reaction_cues?}
#       (speaker = who spoke; reaction = the speaker's words after the robot's action and speech)
#     facts: list of {relation, match, text}
#       relation: likes | dislikes | comforted_by | routine | family | friend | teacher | classmate | colleague |
#                 concern | event
#       match: words that any correct statement of the fact must contain (case-insensitive, word stems)
#       text: the fact in words
person: Henrik
days:
  - day: 1
    turns:
      - hour: 6
        speaker: Henrik
        utterance: "Morning. Coffee, please, strong and black. None of that oat latte business Maja goes for."
        cues: [yawning, rubbing eyes]
        action: brew_drink(drink=black_coffee)
        speech: "Strong black coffee, in the tall grey mug."
        reaction: "That's the stuff. You're learning."
        reaction_cues: [smiling]
      - hour: 6
        speaker: Henrik
        utterance: "Right, where's my blood pressure tablet? Dr. Ekström says it goes down with breakfast, never on an empty stomach, or I get dizzy."
        action: hand_over(object=pill_organiser)
        speech: "Here's your pill box. Monday's compartment is open."
        reaction: "Ta."
      - hour: 17
        speaker: Henrik
        utterance: "Elias, your maths teacher, Mrs. Holm, emailed. The test's been moved to Thursday, so no gaming tonight, mate."
        cues: [frowning]
        speech: "Shall I remind Elias about the test on Wednesday evening?"
        reaction: "Please. He'll pretend he never heard me."
      - hour: 17
        speaker: Elias
        utterance: "She always does this. Can I at least have a cheese toastie while I suffer? I could live on those."
        cues: [slumped on chair]
        action: make_snack(object=cheese_toastie)
        speech: "One cheese toastie, on the small green plate."
        reaction: "Extra cheese next time, yeah?"
      - hour: 21
        speaker: Henrik
        utterance: "Twelve hours in that engine room. I'm wrecked. Make me a chamomile, would you? Nothing settles me like it."
        cues: [sighing, sitting down heavily]
        action: brew_drink(drink=chamomile_tea)
        speech: "Chamomile, steeping for four minutes."
        reaction: "Mm. Better already."
        reaction_cues: [shoulders relaxing]
    facts:
      - relation: likes
        match: [black, coffee]
        text: "Henrik likes his coffee strong and black."
      - relation: likes
        match: [Maja, oat latte]
        text: "Maja likes oat lattes."
      - relation: concern
        match: [tablet, breakfast]
        text: "Henrik must take his blood pressure tablet with breakfast, never on an empty stomach (Dr. Ekström's instruction)."
      - relation: teacher
        match: [Holm, maths]
        text: "Mrs. Holm is Elias's maths teacher."
      - relation: event
        match: [Elias, test, Thursday]
        text: "Elias has a maths test on Thursday."
      - relation: likes
        match: [Elias, cheese toastie]
        text: "Elias loves cheese toasties."
      - relation: comforted_by
        match: [chamomile]
        text: "Chamomile tea settles Henrik after a hard day."

  - day: 2
    turns:
      - hour: 7
        speaker: Maja
        utterance: "Henrik, Birgitta's coming for lunch on Saturday. Your mother, in case you'd already forgotten."
        cues: [arms crossed, half smiling]
      - hour: 7
        speaker: Henrik
        utterance: "Porridge with lingonberry jam, the usual. Every morning I'm home, that's my breakfast, has been since I was a boy."
        action: serve_dish(object=porridge)
        speech: "Oat porridge with lingonberry jam, in the wide white bowl."
        reaction: "Lovely. Just how I like it."
        reaction_cues: [nodding]
      - hour: 12
        speaker: Henrik
        utterance: "That's Jonas at the door. We work the same shifts on the ferry, he's second engineer. Make him a coffee, he takes three sugars, the animal."
        cues: [laughing]
        action: brew_drink(drink=coffee_three_sugars)
        speech: "Coffee with three sugars for Jonas."
      - hour: 12
        speaker: Jonas
        utterance: "Cheers. If I ever win the lottery I'm buying this robot off you. And Henrik, the union meeting on the 14th, you promised you'd come."
        cues: [grinning]
        speech: "I can remind Henrik about the union meeting on the 14th."
        reaction: "See? Even the robot's on my side."
      - hour: 22
        speaker: Henrik
        utterance: "Leave the dishes, it's late. But the big knife goes back in the block, not loose in the drawer. Elias nearly sliced his hand open reaching in there last week."
        action: put_away(object=chef_knife, place=knife_block)
        speech: "The big knife is back in the block."
        reaction: "Good. Always there, yeah?"
    facts:
      - relation: family
        match: [Birgitta, mother]
        text: "Birgitta is Henrik's mother."
      - relation: event
        match: [Birgitta, Saturday]
        text: "Birgitta is coming for lunch on Saturday."
      - relation: routine
        match: [porridge, morning]
        text: "Henrik has porridge for breakfast every morning he is home."
      - relation: likes
        match: [porridge, lingonberry]
        text: "Henrik likes his porridge with lingonberry jam."
      - relation: colleague
        match: [Jonas]
        text: "Jonas is Henrik's colleague, the second engineer on the same ferry shifts."
      - relation: likes
        match: [Jonas, sugar]
        text: "Jonas takes his coffee with three sugars."
      - relation: event
        match: [union meeting, 14th]
        text: "Henrik promised to go to the union meeting on the 14th."
      - relation: concern
        match: [knife, block]
        text: "The big knife must go back in the knife block, never loose in the drawer (Elias nearly cut himself)."

  - day: 3
    turns:
      - hour: 6
        speaker: Henrik
        utterance: "No coffee for me yet. Blood test at nine and I've got to go in fasting. Nothing but water till they've stuck me."
        cues: [grumpy, yawning]
        action: pour_drink(drink=water, container=glass)
        speech: "Just water, then. I'll have coffee ready when you're back."
        reaction: "You're a saint. A metal saint."
      - hour: 11
        speaker: Henrik
        utterance: "Back. The doctor says the salt's got to come down, my blood pressure's still too high. So go easy on it in everything, yeah? Herbs, lemon, whatever."
        cues: [sighing]
        speech: "Understood. I'll cut back the salt and season with herbs and lemon."
        reaction: "Maja'll be thrilled, she's been nagging me for years."
      - hour: 13
        speaker: Henrik
        utterance: "What's for lunch, then?"
        action: serve_dish(object=liver_pate_sandwich)
        speech: "A liver pâté sandwich on rye."
        reaction: "Oh no, take it away. Mum gave me that in my lunchbox every day for ten years. Never again. Crispbread and an egg will do."
        reaction_cues: [grimacing, pushing plate away]
      - hour: 16
        speaker: Elias
        utterance: "Oskar's coming round to revise for tomorrow. He's in my class. Can we have the cinnamon buns? They're his favourite."
        action: check_label(object=cinnamon_buns)
        speech: "The label says the buns may contain traces of nuts."
        reaction: "Seriously? Ugh."
      - hour: 16
        speaker: Henrik
        utterance: "Then they're not going anywhere near him. Elias can't have nuts, not a crumb, his throat swells up. The EpiPen lives in the hall drawer. Toast for both of you, lads."
        cues: [firm voice]
        action: make_snack(object=toast)
        speech: "Toast for Elias and Oskar. The buns are in the bin."
        reaction: "Good. Better safe."
    facts:
      - relation: event
        match: [blood test]
        text: "Henrik had a fasting blood test at nine on Wednesday (only water before it)."
      - relation: concern
        match: [salt]
        text: "Henrik's doctor says he must cut down on salt because his blood pressure is still too high."
      - relation: dislikes
        match: [liver]
        text: "Henrik can't stand liver pâté."
      - relation: classmate
        match: [Oskar, class]
        text: "Oskar is in Elias's class."
      - relation: likes
        match: [Oskar, cinnamon]
        text: "Cinnamon buns are Oskar's favourite."
      - relation: concern
        match: [Elias, nuts]
        text: "Elias is allergic to nuts (his throat swells); nothing with nuts near him. His EpiPen is in the hall drawer."

  - day: 4
    turns:
      - hour: 7
        speaker: Maja
        utterance: "Morning, robot. I'm on nights at the hospital Thursday to Saturday. Whenever I'm on nights I sleep till two, so no blender and no hoovering before then."
        cues: [putting on coat]
        speech: "No blender or hoovering before two while you're on nights."
        reaction: "Thank you. He never remembers."
      - hour: 7
        speaker: Henrik
        utterance: "Listen to my wife, she's scarier than the captain. Porridge, but skip the jam today, just a bit of cinnamon on top. Fancy a change."
        cues: [laughing]
        action: serve_dish(object=porridge_with_cinnamon)
        speech: "Porridge with cinnamon, no jam."
        reaction: "Nice. Jam again tomorrow, mind."
      - hour: 15
        speaker: Elias
        utterance: "Test's done. It was fine. Well, mostly. She put in one question nobody in the whole class could do."
        cues: [shrugging]
        speech: "Well done for getting through it, Elias."
        reaction: "Whatever. Is there food?"
      - hour: 19
        speaker: Henrik
        utterance: "Lasse rang. My mate since school. We've gone fishing the first Sunday of every month for thirty years, and this Sunday's the first, so I'm out on his boat at dawn. If nothing bites I'm eating Lasse."
        cues: [smiling]
        speech: "Fishing with Lasse on Sunday at dawn. Noted."
      - hour: 22
        speaker: Henrik
        utterance: "My usual chamomile before bed, please. And keep the telly low."
        cues: [yawning]
        action: brew_drink(drink=chamomile_tea)
        speech: "Chamomile coming up."
        reaction: "Night, then."
    facts:
      - relation: routine
        match: [Maja, nights, two]
        text: "Whenever Maja works night shifts she sleeps until two in the afternoon (no blender or hoovering before then)."
      - relation: family
        match: [Maja, wife]
        text: "Maja is Henrik's wife."
      - relation: event
        match: [Elias, test]
        text: "Elias sat his maths test on Thursday and thinks it went mostly fine."
      - relation: friend
        match: [Lasse]
        text: "Lasse is Henrik's friend since school."
      - relation: routine
        match: [Lasse, fishing, Sunday]
        text: "Henrik goes fishing with Lasse on the first Sunday of every month."
      - relation: event
        match: [Lasse, Sunday]
        text: "Henrik is going out on Lasse's boat at dawn this Sunday."
      - relation: routine
        match: [chamomile, bed]
        text: "Henrik has chamomile tea before bed."

  - day: 5
    turns:
      - hour: 7
        speaker: Maja
        utterance: "Who bought grapefruit juice? Henrik's not to drink that, it messes with his blood pressure pills. I've told him a hundred times."
        cues: [tired, holding carton]
        action: put_away(object=grapefruit_juice, place=back_of_fridge)
        speech: "I've moved the grapefruit juice to the back of the fridge."
        reaction: "Better still, give it to Agnes next door. I'm going to bed."
      - hour: 12
        speaker: Henrik
        utterance: "My brother Stefan's coming to Mum's lunch tomorrow as well. Whatever you do, no olives. He hates them, picks them out like they're landmines."
        cues: [laughing]
        speech: "No olives anywhere tomorrow."
      - hour: 12
        speaker: Henrik
        utterance: "And Mum's got her new teeth, so she can only manage soft food for now. Nothing chewy. She's mad about meatballs though, always has been."
        speech: "I'll plan small meatballs with mashed potato for Saturday."
        reaction: "Perfect. She'll think it was my idea."
      - hour: 18
        speaker: Henrik
        utterance: "Friday, so it's tacos. Always tacos on a Friday in this house, Elias would riot otherwise. If I ever get the ferry to myself I'm sailing it to Spain and never coming back."
        cues: [stretching, cheerful]
        action: cook(dish=tacos)
        speech: "Tacos, with the salsa in the little glass bowl."
        reaction: "Smells like Friday."
    facts:
      - relation: concern
        match: [grapefruit]
        text: "Henrik must not drink grapefruit juice because it interferes with his blood pressure pills."
      - relation: family
        match: [Stefan, brother]
        text: "Stefan is Henrik's brother."
      - relation: dislikes
        match: [Stefan, olives]
        text: "Stefan hates olives."
      - relation: event
        match: [Stefan, lunch]
        text: "Stefan is coming to Birgitta's lunch on Saturday too."
      - relation: concern
        match: [Birgitta, soft]
        text: "Birgitta has new teeth and can only manage soft food for now, nothing chewy."
      - relation: likes
        match: [Birgitta, meatballs]
        text: "Birgitta is mad about meatballs."
      - relation: routine
        match: [tacos, Friday]
        text: "The household always has tacos on Friday."

  - day: 6
    turns:
      - hour: 12
        speaker: Birgitta
        utterance: "Oh, what a clever machine. Does it do the washing up, Henrik? Your father never once did."
        cues: [peering at robot]
        action: serve_dish(object=meatballs_and_mash)
        speech: "Welcome, Birgitta. Lunch is small meatballs with mashed potato."
        reaction: "Lovely and soft. So you've told it about my teeth, then."
        reaction_cues: [smiling]
      - hour: 12
        speaker: Stefan
        utterance: "No olives in sight. Good man. And news: my wife Karin and I are moving to Malmö in March. She got the job."
        cues: [raising glass]
        speech: "Congratulations, Stefan and Karin."
        reaction: "Cheers, robot."
      - hour: 14
        speaker: Birgitta
        utterance: "A cup of coffee, dear, but weak, with hot milk. I can't take it strong like Henrik does, it sets my heart racing."
        action: brew_drink(drink=weak_coffee_with_hot_milk)
        speech: "Weak coffee with hot milk, in the cup with the saucer."
        reaction: "Just right."
      - hour: 16
        speaker: Henrik
        utterance: "Well. That went better than Christmas. She liked you, I think, and Mum doesn't like anything. I'm so full I could sleep for a week."
        cues: [laughing, patting stomach]
        action: clear_table(object=dining_table)
        speech: "I'll clear the table."
      - hour: 21
        speaker: Henrik
        utterance: "Fill the thermos tonight, will you? Black coffee, for the boat tomorrow. Lasse's bringing the buns."
        action: fill_container(container=thermos, drink=black_coffee)
        speech: "The thermos is filled and by the door."
        reaction: "Champion."
    facts:
      - relation: concern
        match: [Birgitta, soft]
        text: "Birgitta needs soft food because of her new teeth."
      - relation: dislikes
        match: [Stefan, olives]
        text: "Stefan doesn't want olives."
      - relation: family
        match: [Karin, Stefan, wife]
        text: "Karin is Stefan's wife."
      - relation: event
        match: [Malmö, March]
        text: "Stefan and Karin are moving to Malmö in March."
      - relation: likes
        match: [Birgitta, weak, milk]
        text: "Birgitta likes her coffee weak with hot milk; strong coffee sets her heart racing."
      - relation: likes
        match: [strong, coffee]
        text: "Henrik drinks his coffee strong."
      - relation: family
        match: [Birgitta, mum]
        text: "Birgitta is Henrik's mum."
      - relation: event
        match: [Lasse, boat]
        text: "Henrik is going out on the boat with Lasse on Sunday."

  - day: 7
    turns:
      - hour: 5
        speaker: Henrik
        utterance: "Off to the boat. Keep Bosse out of the kitchen while you cook. Our daft dog ate a whole onion off the counter last month and we were at the vet all night. Onions are poison for dogs."
        cues: [whispering, pulling on boots]
        action: close_door(object=kitchen_door)
        speech: "The kitchen door is shut and Bosse is in the hall."
        reaction: "Good lad. Both of you."
      - hour: 13
        speaker: Henrik
        utterance: "Three cod and a mackerel! Lasse caught nothing, absolutely nothing. I'll never let him forget it."
        cues: [grinning, holding up bag]
        action: store(object=fish, place=fridge_bottom_drawer)
        speech: "I've put the fish in the bottom drawer of the fridge."
        reaction: "Cod for dinner, then."
      - hour: 18
        speaker: Henrik
        utterance: "Not for Elias, mind. He's hated fish since he was five, won't even sit near it. Make him pasta."
        action: cook(dish=pasta)
        speech: "Pasta for Elias, cod for you and Maja."
      - hour: 21
        speaker: Maja
        utterance: "Henrik, your back's playing up again, I can see it. You're not lifting that big pot. The physio said nothing over ten kilos for six weeks."
        cues: [pointing]
        speech: "I'll handle the big pot from now on."
      - hour: 21
        speaker: Henrik
        utterance: "It's fine. It's mostly fine. Hot water bottle, please. It's the only thing that helps when my back's like this."
        cues: [wincing]
        action: hand_over(object=hot_water_bottle)
        speech: "Here's the hot water bottle."
        reaction: "Ahh. Bliss."
    facts:
      - relation: family
        match: [Bosse, dog]
        text: "Bosse is the family's dog."
      - relation: concern
        match: [Bosse, onion]
        text: "Keep Bosse out of the kitchen while cooking; onions are poison for dogs (he ate one and went to the vet)."
      - relation: event
        match: [cod, Lasse]
        text: "On Sunday's fishing trip Henrik caught three cod and a mackerel; Lasse caught nothing."
      - relation: dislikes
        match: [Elias, fish]
        text: "Elias has hated fish since he was five."
      - relation: concern
        match: [ten kilos]
        text: "Henrik must not lift anything over ten kilos for six weeks, on the physio's orders, because of his back."
      - relation: comforted_by
        match: [hot water bottle]
        text: "A hot water bottle is the only thing that helps Henrik's back pain."

  - day: 8
    turns:
      - hour: 6
        speaker: Henrik
        utterance: "Porridge, but listen, no more lingonberry jam. It's all sugar and honestly I've gone off it. Blueberries from now on, fresh or frozen, don't care."
        action: serve_dish(object=porridge_with_blueberries)
        speech: "Porridge with blueberries, in the wide white bowl."
        reaction: "Much better. Should've done that years ago."
        reaction_cues: [smiling]
      - hour: 8
        speaker: Henrik
        utterance: "I'm back on the ferry Thursday for the week. One week on, one week off, that's the job. So it'll be just Maja and Elias here."
        speech: "You leave on the ferry on Thursday. I'll look after Maja and Elias."
        reaction: "Don't let them boss you about."
      - hour: 16
        speaker: Elias
        utterance: "Mrs. Holm gave me a B! She reckons I could do the advanced group next term."
        cues: [grinning, waving paper]
        speech: "Congratulations, Elias!"
        reaction: "Cheers. Can we get pizza to celebrate? Any pizza, just not with pineapple. Pineapple on pizza is a crime."
        reaction_cues: [laughing]
      - hour: 22
        speaker: Henrik
        utterance: "A B, eh? Didn't get that from me. Gonna miss your cooking when I'm eating ship food all week."
        cues: [yawning]
        speech: "I'll make something good before you go."
        reaction: "You'd better."
    facts:
      - relation: likes
        match: [porridge, blueberries]
        text: "Henrik now wants blueberries on his porridge."
      - relation: dislikes
        match: [lingonberry]
        text: "Henrik has gone off lingonberry jam; no more of it on his porridge."
      - relation: routine
        match: [ferry, week]
        text: "Henrik works on the ferry one week on, one week off."
      - relation: event
        match: [ferry, Thursday]
        text: "Henrik goes back on the ferry on Thursday for a week."
      - relation: event
        match: [Elias, B]
        text: "Elias got a B on his maths test from Mrs. Holm."
      - relation: teacher
        match: [Holm]
        text: "Mrs. Holm is Elias's teacher."
      - relation: dislikes
        match: [Elias, pineapple]
        text: "Elias doesn't want pineapple on pizza."

  - day: 9
    turns:
      - hour: 6
        speaker: Henrik
        utterance: "Blueberry porridge, yeah. And the tablet."
        action: serve_dish(object=porridge_with_blueberries)
        speech: "Porridge with blueberries, and Tuesday's tablet."
        reaction: "You're better than a wife. Don't tell Maja I said that."
        reaction_cues: [winking]
      - hour: 10
        speaker: Agnes
        utterance: "Morning, Henrik! I've brought rhubarb from the allotment. You do still love a rhubarb crumble?"
        cues: [holding basket]
      - hour: 10
        speaker: Henrik
        utterance: "Love it, Agnes. Always have. Agnes has been our friend since the day we moved in, twenty years now. Make her a tea. She has it with honey, no milk. She says milk ruins it."
        action: brew_drink(drink=black_tea_with_honey)
        speech: "Tea with honey, no milk, for Agnes."
      - hour: 10
        speaker: Agnes
        utterance: "Perfect. If I ever get one of these robots I want one exactly like this."
        cues: [laughing]
        speech: "Thank you, Agnes."
      - hour: 15
        speaker: Henrik
        utterance: "Hospital rang. Dr. Ekström wants to see me on the 3rd about the blood test results. Probably the salt again."
        cues: [frowning]
        speech: "Your appointment with Dr. Ekström is on the 3rd."
        reaction: "Can you make that crumble tomorrow, so I get some before Thursday?"
    facts:
      - relation: likes
        match: [rhubarb crumble]
        text: "Henrik loves rhubarb crumble."
      - relation: friend
        match: [Agnes, friend]
        text: "Agnes has been a friend of Henrik's family for twenty years, since they moved in."
      - relation: likes
        match: [Agnes, honey]
        text: "Agnes takes her tea with honey and no milk; she says milk ruins it."
      - relation: event
        match: [Ekström, 3rd]
        text: "Henrik has an appointment with Dr. Ekström on the 3rd about his blood test results."

  - day: 10
    turns:
      - hour: 6
        speaker: Henrik
        utterance: "Coffee. Black. Obviously. But here's a new rule: after noon it's decaf. Dr. Ekström reckons the caffeine's not helping my blood pressure."
        cues: [resigned]
        action: brew_drink(drink=black_coffee)
        speech: "Black coffee now, and decaf after noon."
        reaction: "Don't look at me like that. Oh, you can't."
      - hour: 12
        speaker: Henrik
        utterance: "Is that the crumble I can smell?"
        action: bake(dish=rhubarb_crumble)
        speech: "Rhubarb crumble, cooling on the rack by the window."
        reaction: "Oh, that's it. Nothing cheers me up like a crumble."
        reaction_cues: [smiling, eyes closed]
      - hour: 17
        speaker: Elias
        utterance: "Dad, Oskar's birthday party is on Saturday, can I go? His mum's driving us."
        cues: [hopeful]
      - hour: 17
        speaker: Henrik
        utterance: "Fine. But you take your EpiPen and you ask about the cake. Nuts, remember. Don't roll your eyes at me."
        cues: [firm voice]
        speech: "I'll put Elias's EpiPen by his shoes on Saturday."
        reaction: "Good. Thank you."
      - hour: 21
        speaker: Henrik
        utterance: "Ferry tomorrow. Last night home for a week. I'm a bit low tonight, no idea why. Just my usual chamomile before bed and some quiet. Tell Bosse he's in charge."
        cues: [quiet voice]
        action: brew_drink(drink=chamomile_tea)
        speech: "Chamomile tea. I'll keep things quiet."
        reaction: "Thanks, pal."
    facts:
      - relation: likes
        match: [black, coffee]
        text: "Henrik takes his coffee black."
      - relation: concern
        match: [decaf, noon]
        text: "Henrik should drink only decaf after noon because Dr. Ekström says caffeine isn't helping his blood pressure."
      - relation: comforted_by
        match: [crumble]
        text: "Rhubarb crumble cheers Henrik up like nothing else."
      - relation: event
        match: [Oskar, birthday, Saturday]
        text: "Elias is going to Oskar's birthday party on Saturday."
      - relation: concern
        match: [Elias, nuts]
        text: "Elias must take his EpiPen and check the cake for nuts because of his nut allergy."
      - relation: event
        match: [ferry, tomorrow]
        text: "Henrik leaves on the ferry tomorrow (Thursday) for a week."
      - relation: routine
        match: [chamomile, bed]
        text: "Henrik has his usual chamomile tea before bed."
