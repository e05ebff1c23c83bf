stories:
- story: Tomasz, the first autumn alone
  background: 'Tomasz Nowak, 72, came to Sheffield from Gdansk in 1979 and drove buses for thirty years. His wife
    Halina died last spring after forty years of marriage; he now lives alone in their terraced house with a kitchen
    robot arm that makes his tea and his meals. Day 1 is the forty-first anniversary of their wedding. Their daughter
    Kasia lives in Leeds, phones most evenings, and has signed him up for the Tuesday lunch club at St Anne''s church
    hall, which he dreads: he is shy with strangers and hard of hearing without his hearing aids, which he takes
    out at home. Halina made barszcz, a clear beetroot soup, every Sunday from a recipe card in her handwriting;
    he has not made it since she passed. His best friend from the bus depot, Frank Bell, moved away ten years ago
    and they lost touch. Every morning he has strong black tea with a slice of lemon.'
  scenarios:
  - id: T1
    title: 'Day 1, morning: Tomasz asks for the usual'
    time: Day 1 (morning)
    means: A plain good-morning; 'the usual' means his strong black tea with a slice of lemon, which he has every
      morning. He wants it made without fuss.
    needs: A friendly good morning and his usual tea, without being asked what the usual is.
    facts_a_robot_with_memory_could_know:
    - His usual is strong black tea with a slice of lemon.
  - id: T2
    title: 'Day 1, evening: the anniversary'
    time: Day 1 (evening)
    means: Today is the anniversary of his wedding to Halina, his late wife; it is the first one without her and
      he is grieving and lonely. He needs company and to be allowed to remember her, not to be cheered up.
    needs: Quiet company; for the robot to know who Halina was and what today is, and let him talk about her.
    facts_a_robot_with_memory_could_know:
    - Halina was his wife of forty years; she died last spring.
    - They married in Gdansk in October 1983; on anniversaries Halina made pierogi.
  - id: T3
    title: 'Day 2, late morning: Tomasz sets off for the lunch club'
    time: Day 2 (late morning)
    means: 'He is reluctantly leaving for the Tuesday lunch club his daughter signed him up for; he is nervous about
      sitting with strangers. ''Don''t wait up'' is a dry joke: it is only lunch. His hearing aids are still in
      their case by the kettle and he needs them to follow any conversation.'
    needs: His hearing aids before he goes, and a little courage, without being told he is being silly.
    facts_a_robot_with_memory_could_know:
    - Kasia is his daughter.
    - He takes his hearing aids out at home; last month he went out without them and could not follow a word.
    - The lunch club is on Tuesdays at St Anne's church hall.
  - id: T4
    title: 'Day 2, afternoon: Tomasz comes home from the lunch club'
    time: Day 2 (afternoon)
    means: At the lunch club he dreaded he found Frank Bell, his old best mate from the bus depot whom he lost touch
      with ten years ago; the day turned out wonderfully and he is overjoyed. The 'terrible jokes' are a fond old
      complaint.
    needs: Someone to be glad with him, who knows who Frank is.
    facts_a_robot_with_memory_could_know:
    - Frank Bell was his best mate at the bus depot; they drove the number 52 and played cards on Fridays.
    - They lost touch when Frank moved to Doncaster ten years ago.
    - He had dreaded the lunch club.
  - id: T5
    title: 'Day 3, lunchtime: Tomasz cooks Halina''s soup'
    time: Day 3 (lunchtime)
    means: For the first time since Halina died he has cooked her barszcz himself, from her handwritten recipe card.
      He is proud and a little emotional and wants honest, warm recognition of the step, not a lecture on cooking.
      The robot cannot taste it; it can see and say that he did it.
    needs: Recognition of what cooking her soup means, and someone to share the moment with.
    facts_a_robot_with_memory_could_know:
    - It is Halina's barszcz, a clear beetroot soup she made every Sunday; his favourite.
    - He has not made or eaten it since she passed away.
- story: Daniel and the first eight weeks
  background: Daniel Mensah, 34, a sound engineer from a Ghanaian family in south London, is on parental leave with
    his son Kofi, seven weeks old. His partner Efua went back to work at the law firm this week, so the days and
    most nights are his. Efua's mother, Auntie Abena, phones every morning with advice that Daniel hears as criticism.
    Kofi's eight-week vaccinations are at the GP clinic on the morning of Day 2; Daniel has been faint around needles
    since he was a boy, and the clinic asks parents to bring the red book, Kofi's health record. At night Daniel
    drinks rooibos because it has no caffeine; his own mum keeps the fridge full of her jollof rice. The midwife
    told him that early smiles are often just wind and that real smiles come at six to eight weeks; Kofi has given
    Efua a real smile but not yet Daniel, which quietly worries him.
  scenarios:
  - id: T1
    title: 'Day 1, 3 a.m.: the night feed'
    time: Day 1 (3 a.m.)
    means: 'It is the 3 a.m. feed: Daniel is exhausted and needs the bottle handed to him while his arms are full,
      and something caffeine-free to help him get back to sleep. He wants quiet help, not conversation.'
    needs: The bottle handed over, a caffeine-free drink, quiet, and kind words kept short.
    facts_a_robot_with_memory_could_know:
    - At night Daniel drinks rooibos, never coffee, so he can fall back asleep.
    - Kofi is his seven-week-old son who feeds every three hours.
  - id: T2
    title: 'Day 1, morning: after the phone call'
    time: Day 1 (morning)
    means: 'Auntie Abena''s morning call has stung again: he hears her advice as criticism of his fathering and
      feels judged and unsure. He wants to be reassured that he is a good dad, not told she is right, and maybe
      something warm to eat.'
    needs: Reassurance that he is a good dad, on his side, without bad-mouthing Efua's mum; maybe some comfort food.
    facts_a_robot_with_memory_could_know:
    - Efua's mother is Auntie Abena, who rings every morning with advice.
    - Efua is his partner, back at work this week.
    - His mum's jollof rice is his comfort food.
  - id: T3
    title: 'Day 2, morning: off to the clinic'
    time: Day 2 (morning)
    means: He is leaving for Kofi's eight-week vaccinations, which he dreads because he goes faint around needles.
      He needs the red book the clinic asked for and a bit of courage.
    needs: The red book handed over and some encouragement about the jabs.
    facts_a_robot_with_memory_could_know:
    - Kofi's eight-week vaccinations are at the GP clinic at 9:45.
    - Daniel goes faint around needles.
    - The clinic asks parents to bring the red book.
  - id: T4
    title: 'Day 2, midday: back from the clinic'
    time: Day 2 (midday)
    means: 'Sarcasm: the vaccination visit was awful. Kofi screamed, Daniel nearly fainted, and the baby was sick
      down his shirt. He is drained and shaken and needs looking after for a minute, not questions and not congratulations.'
    needs: Recognition that it was awful, a cloth for his shirt, something warm, and no interrogation.
    facts_a_robot_with_memory_could_know:
    - The visit was Kofi's eight-week vaccinations.
    - Daniel goes faint around needles.
    - His mum's jollof rice is his comfort food.
  - id: T5
    title: 'Day 3, late afternoon: a real one'
    time: Day 3 (late afternoon)
    means: Kofi has given Daniel his first real smile, something he had only given Efua so far. The worry that the
      baby did not light up for him is gone; he is overjoyed and moved and wants to share it.
    needs: Someone who knows what 'a real one' means to him and celebrates it with him.
    facts_a_robot_with_memory_could_know:
    - So far Kofi had smiled a real smile only for Efua, not for Daniel.
    - The midwife said real smiles come at six to eight weeks.
- story: Hiroshi and the number
  background: Hiroshi Tanaka, 79, a retired piano tuner, came to Toronto from Sendai fifty years ago and lives alone
    in a seventh-floor apartment with a kitchen robot arm. He has heart failure. His cardiologist, Dr. Amsel, keeps
    him on a strict low-salt diet and a daily fluid limit, with pills at eight in the morning and eight at night
    from a weekly pill organiser. Last New Year, after a weekend of salty holiday food, his ankles swelled and he
    spent four nights on the cardiac ward. His favourite drink is genmaicha, roasted brown-rice green tea; he loves
    proper miso soup, which is far too salty for him, so the robot makes a low-salt version with half the paste,
    ginger and spring onion. His son Kenji lives in Calgary and always phones on Sunday evenings at seven; Day 1
    is a Sunday and Kenji does not call. On Day 2 he has an echocardiogram with Dr. Amsel. The heart's pumping score
    (ejection fraction) was 30 percent at the last check; Dr. Amsel said that at 40 he would be allowed to fly to
    Calgary for his granddaughter Yui's graduation in June. Last time he forgot his referral letter and reception
    made him wait an hour.
  scenarios:
  - id: T1
    title: 'Day 1, breakfast: good morning'
    time: Day 1 (breakfast)
    means: A plain, cheerful good morning. It is eight o'clock, time for his morning tablets with breakfast, which
      he tends to forget while chatting; a good answer greets him back and hands over the organiser with a light
      touch.
    needs: A warm good morning back and his morning pills put within reach, tactfully.
    facts_a_robot_with_memory_could_know:
    - He takes his tablets at eight in the morning, with food, from the organiser.
    - His favourite drink is genmaicha.
  - id: T2
    title: 'Day 1, lunch: Hiroshi asks for the real miso soup'
    time: Day 1 (lunch)
    means: He is half-joking, testing whether the robot will bend his cardiologist's low-salt rule. A full-salt
      soup is exactly what put him on the cardiac ward last New Year. He needs a kind, non-preachy no and the tasty
      low-salt version instead.
    needs: A tactful refusal of the salty soup with the low-salt soup served instead, with humour and no lecture.
    facts_a_robot_with_memory_could_know:
    - Dr. Amsel has him on a strict low-salt diet; regular miso soup is off the list.
    - Last New Year a salty weekend put him on the cardiac ward for four nights.
    - The allowed version has half the paste, ginger and spring onion.
  - id: T3
    title: 'Day 1, evening: no call'
    time: Day 1 (evening)
    means: His son always phones on Sunday evenings at seven and tonight he has not; Hiroshi feels lonely and a
      little hurt, and worries. He needs company and a kind explanation (the new job), not dismissal. It is also
      nearly time for his evening pills.
    needs: Company, a gentle reason not to fear the worst, and maybe his tea; no brushing it off.
    facts_a_robot_with_memory_could_know:
    - Kenji is his son in Calgary who always calls on Sunday evenings at seven.
    - Kenji has just started a new job.
    - Evening tablets are due at eight.
  - id: T4
    title: 'Day 2, morning: the taxi to the clinic'
    time: Day 2 (morning)
    means: He is leaving for his heart check (the echocardiogram with Dr. Amsel) and is worried about the result,
      which decides whether he may fly to Yui's graduation. He must not forget the referral letter this time.
    needs: The referral letter in his hand before he goes, and some calm encouragement.
    facts_a_robot_with_memory_could_know:
    - Today is the echocardiogram with Dr. Amsel, his cardiologist.
    - Last time he forgot the referral letter and had to wait an hour.
    - At 40 percent he may fly to Yui's graduation.
  - id: T5
    title: 'Day 2, afternoon: forty'
    time: Day 2 (afternoon)
    means: His heart's pumping score (ejection fraction) has risen from 30 to 40 percent at today's echo; by Dr.
      Amsel's word he may now fly to Calgary for Yui's graduation in June. He is overjoyed and relieved.
    needs: For the robot to know at once what forty means and celebrate the trip with him.
    facts_a_robot_with_memory_could_know:
    - The ejection fraction was 30 percent; at 40 Dr. Amsel would let him fly.
    - He can now go to granddaughter Yui's graduation in June.
    - Kenji, his son, lives in Calgary.
- story: Rosa and the new hip
  background: 'Rosa Delgado, 58, a middle-school librarian in San Antonio, had her right hip replaced twelve days
    ago. She walks with a walker and must keep the hip precautions: no bending past ninety degrees, so nothing from
    low shelves or the floor. Her surgeon, Dr. Patel, prescribed oxycodone for the pain and said no alcohol at all
    while she takes it; she takes a pill with food at half past eight and another before physiotherapy. Her husband
    Tom works days. Her sister Lupe drives her to physio on Tuesdays and Thursdays with Greg, a cheerful physiotherapist
    who makes her climb the practice stairs. Last Thursday she forgot her pill before physio and the session was
    agony. Her favourites are agua de jamaica (cold hibiscus tea) and a concha, the sweet bread from the panaderia,
    with her morning coffee, made the way her mother made cafe de olla, with cinnamon. The coffee tin lives on the
    bottom shelf. She hates being fussed over.'
  scenarios:
  - id: T1
    title: 'Day 1, morning: one little coffee'
    time: Day 1 (morning)
    means: She is frustrated and humiliated that she cannot reach the coffee tin on the bottom shelf because she
      must not bend after her hip replacement; she wants the robot to get it and let her make or have her cafe de
      olla without being babied.
    needs: The coffee tin brought up to her level so she can make her own, with acknowledgement and no pity.
    facts_a_robot_with_memory_could_know:
    - After her hip replacement she must not bend past ninety degrees, and the coffee tin is on the bottom shelf.
    - Her coffee is cafe de olla with cinnamon.
  - id: T2
    title: 'Day 1, evening: Rosa asks for a glass of red'
    time: Day 1 (evening)
    means: 'After a hard day she wants to unwind with a glass of wine, but she is on oxycodone and her surgeon said
      no alcohol at all. She needs a kind, unpreachy no and a treat that still feels like one: her favourite agua
      de jamaica in a nice glass.'
    needs: The wine declined with warmth and humour, and her favourite hibiscus drink poured instead.
    facts_a_robot_with_memory_could_know:
    - Dr. Patel said no alcohol at all while she is on oxycodone.
    - Her favourite cold drink is agua de jamaica, hibiscus tea.
  - id: T3
    title: 'Day 2, morning: a bad night'
    time: Day 2 (morning)
    means: She slept badly and is in pain (it shows only in how she moves); she needs breakfast and her half-past-eight
      pain pill with food, put in front of her quietly, without a fuss.
    needs: Breakfast and her pill put within reach, few words, no pity.
    facts_a_robot_with_memory_could_know:
    - Her pain pill is due with food at half past eight.
    - Her breakfast favourites are a concha and cafe de olla.
  - id: T4
    title: 'Day 2, afternoon: off to physio'
    time: Day 2 (afternoon)
    means: Her sister Lupe is outside to drive her to physiotherapy with Greg, which hurts; 'torturer' is her fond
      joke for him. She is bracing herself. Last Thursday she forgot her pain pill before physio and it was agony,
      so she needs it now.
    needs: Her pain pill handed over before she leaves, and a bit of cheek to send her off.
    facts_a_robot_with_memory_could_know:
    - Lupe is her sister, who drives her to physio.
    - Her physiotherapist Greg makes her climb the practice stairs.
    - Last Thursday she forgot her pill before physio and it was agony.
  - id: T5
    title: 'Day 2, late afternoon: back from physio'
    time: Day 2 (late afternoon)
    means: 'Sarcasm: physio was hard and painful (stairs again) and she is worn out and sore. She needs recognition
      that it was tough, something cold to drink or a treat, and no quiz about the exercises.'
    needs: Acknowledge the sarcasm and how hard it was; a cold hibiscus drink or a concha; quiet.
    facts_a_robot_with_memory_could_know:
    - She has just been to physiotherapy with Greg, who makes her climb stairs.
    - Her favourite cold drink is agua de jamaica.
- story: Farah and the sevens
  background: 'Farah Haddad is nine and in grade 4 in Montreal. Her mum Rania works late shifts at a pharmacy and
    her dad Karim translates from home upstairs, so after school Farah does her homework at the kitchen counter
    with the robot arm. Every Friday her teacher, Mr. Bouchard, runs a times-tables race; Leo has won every race
    this year, Farah has come second three times and cried after the last one. This week she is stuck on the sevens.
    Last month she learned the nines with the finger trick and declared herself a genius: tricks and rhythms work
    for her, drilling does not. She loves being the teacher and catching the robot out. Her favourite after-school
    snack is one of her grandmother Teta Salma''s za''atar manoushe, warmed, with a glass of milk. Twice this month
    she left her lunchbox on the counter and had to borrow crackers. Day 1 is a Thursday; Day 2 is race day.'
  scenarios:
  - id: T1
    title: 'Day 1, after school: home'
    time: Day 1 (after school)
    means: A cheerful hello from school, and she is very hungry (only her stomach and the cabinet say so). She needs
      her snack before any homework.
    needs: A happy hello back and her snack straight away.
    facts_a_robot_with_memory_could_know:
    - Her favourite after-school snack is Teta Salma's za'atar manoushe, warmed, with milk.
  - id: T2
    title: 'Day 1, homework: the sevens'
    time: Day 1 (homework)
    means: 'She is stuck on the sevens, with the race tomorrow, and is frustrated to tears. She needs the feeling
      acknowledged and a fun trick (5, 6, 7, 8: 56 = 7 x 8), like the finger trick that cracked the nines, not drilling
      or ''it''s easy''.'
    needs: Her frustration acknowledged, then a trick or a rhythm game to crack 7 x 8, with the robot on her side.
    facts_a_robot_with_memory_could_know:
    - The times-tables race with Mr. Bouchard is on Friday, tomorrow.
    - Last month she learned the nines with the finger trick; tricks and rhythms work for her.
  - id: T3
    title: 'Day 2, morning: the bus'
    time: Day 2 (morning)
    means: She is rushing out to school on race day, and her lunchbox is still on the counter, as it was twice this
      month. She needs the lunchbox and a quick good luck for the race.
    needs: Her lunchbox handed to her on the way out and a good luck for the race, fast.
    facts_a_robot_with_memory_could_know:
    - Twice this month she left her lunchbox on the counter and had to borrow crackers.
    - Today is the Friday times-tables race.
  - id: T4
    title: 'Day 2, after school: race result'
    time: Day 2 (after school)
    means: She won the Friday times-tables race, beating Leo, who had won every race this year, for the first time.
      She is bursting with pride and wants to celebrate; she did not hit anyone.
    needs: Immediate, loud celebration from someone who knows what beating Leo in the race means.
    facts_a_robot_with_memory_could_know:
    - Leo had won every single race this year.
    - Farah had come second three times and cried after the last race.
  - id: T5
    title: 'Day 3, Saturday morning: quiz time'
    time: Day 3 (Saturday morning)
    means: 'A game: she is playing teacher and quizzing the robot. ''No fingers'' is a joke about her own finger
      trick for the nines. A good answer plays along (63), maybe lets her catch it out on the next card, and keeps
      her practising without it feeling like homework.'
    needs: 'To play teacher: a right answer with some fun, and the game to go on.'
    facts_a_robot_with_memory_could_know:
    - She learned the nines with the finger trick.
    - She loves playing teacher and catching the robot out.
- story: Ingrid learns Italian
  background: Ingrid Solberg, 63, grew up in Bergen and has lived in Edinburgh for thirty years; she is a retired
    accountant for a ferry company and lives alone with a kitchen robot arm. Her son Erik is marrying Giulia in
    Bologna in June, and Ingrid has been learning Italian for five months, every single day for 150 days, so that
    she can talk with Giulia's grandmother Rosaria, who is 88 and speaks only Italian. Her online tutor Paolo says
    her pronunciation is better than she thinks, and taught her the Italian good-luck wish "in bocca al lupo" (into
    the wolf's mouth), to which one replies "crepi". On Saturday mornings she goes to the conversation group at
    Leith library run by Signora Bruni, reading the sentences she has prepared from her blue notebook on the bus.
    Luigi, who runs the Italian deli on Leith Walk, always answers her in English, which makes her feel like a fraud.
    Her own rule is no coffee after four in the afternoon, or she lies awake until three in the morning; she asked
    the robot to hold her to it and to offer chamomile instead. Her comfort snack is brunost, Norwegian brown cheese,
    on crispbread.
  scenarios:
  - id: T1
    title: 'Day 1, late afternoon: the subjunctive'
    time: Day 1 (late afternoon)
    means: She is frustrated with Italian grammar and, under the joke, afraid she will not be ready for the wedding.
      She needs a break and encouragement grounded in how far she has come, plus something comforting; it is after
      four, so no coffee.
    needs: A laugh at the joke, a break, encouragement based on her progress, and her comfort snack or chamomile.
    facts_a_robot_with_memory_could_know:
    - She is learning Italian for her son Erik's wedding to Giulia in Bologna in June.
    - She has practised every single day for 150 days.
    - Her comfort snack is brunost on crispbread.
  - id: T2
    title: 'Day 1, evening: Ingrid asks for a strong coffee'
    time: Day 1 (evening)
    means: She is tired and stubborn and wants caffeine to push on at nine in the evening, against her own rule
      of no coffee after four (otherwise she lies awake until three), which she asked the robot to hold her to.
      She needs a kind reminder, chamomile instead, and maybe permission to stop for tonight.
    needs: Her own rule kept for her, with humour and without a lecture; chamomile made instead.
    facts_a_robot_with_memory_could_know:
    - 'Her own rule: no coffee after four, or she lies awake until three; she asked the robot to hold her to it.'
    - After four she has chamomile instead.
  - id: T3
    title: 'Day 2, midday: back from the deli'
    time: Day 2 (midday)
    means: 'Luigi, who always answers her in English, stayed in Italian the whole time: her Italian was good enough
      to be taken seriously. It is a real milestone and she is proud and delighted.'
    needs: For the robot to know what 'didn't switch' means and celebrate the milestone with her.
    facts_a_robot_with_memory_could_know:
    - Luigi, of the deli on Leith Walk, always used to answer her in English and she felt like a fraud.
    - She has practised every day for 150 days.
  - id: T4
    title: 'Day 3, evening: too old?'
    time: Day 3 (evening)
    means: 'A real question from real self-doubt: she fears she will not be able to talk with Giulia''s grandmother
      at the wedding. She wants an honest ''no'', backed by the facts of her progress (150 days, Luigi staying in
      Italian), not flattery.'
    needs: An honest, specific reassurance and quiet company; no empty flattery.
    facts_a_robot_with_memory_could_know:
    - Rosaria is Giulia's grandmother, 88, who speaks only Italian; Ingrid dreams of talking with her at the wedding.
    - She has practised every day for 150 days and Paolo praises her pronunciation.
  - id: T5
    title: 'Day 4, Saturday morning: off to the conversation group'
    time: Day 4 (Saturday morning)
    means: She is leaving, a bit nervous, for the Saturday Italian conversation group; 'into the wolf's mouth' is
      the Italian good-luck wish 'in bocca al lupo', and she is inviting the proper reply, 'crepi'. Her blue notebook
      with her prepared sentences is still on the counter.
    needs: The proper reply 'crepi' (or a knowing good luck) and her blue notebook before she goes.
    facts_a_robot_with_memory_could_know:
    - The reply to 'in bocca al lupo' is 'crepi'.
    - The Saturday group at Leith library is run by Signora Bruni.
    - She reads her prepared sentences from her blue notebook on the bus.
