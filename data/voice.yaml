# The speech generator's wordings (robochar.expression.realize). Written from general conversational English for a
# companion at home, for any person and situation: never from a story's text, the paper's answers, a judge's word
# list or a simulated person's word list (tests/test_voice_sources.py prints what any of those share with this file
# and fails on a 4-word sequence of the paper's answers).
#
# Each speech act lists wordings as "text | markers". Markers are the style dimensions of robochar.expression.style
# (excl enth warm blunt tease hedge worry calm plan loose novel routine formal); the selector prefers the wordings
# whose markers fit the robot's trait levels. Slots: {feeling} (the person's emotion as an adjective), {state},
# {topic} (the event the words are about: "the fluids final"), {Topic} (capitalised), {who} (a person the words name),
# {fact} (what memory says of them, said to the person), {pred} (that fact after the name), {obj} {drink} {container}
# (the action's objects in words; "your favourite X" where memory says so), {request}, {reason}, {when}.
# A wording whose slot is empty is not used. Sentences end in . ! or ?; the realiser may turn a "." into "!" (excl),
# put a filler before the first sentence (hedge) and the person's name in one sentence (name use).
version: 1

acts:
  greet:
    - "Hi. | blunt routine"
    - "Hello. | formal calm"
    - "Hey, there you are! | excl enth"
    - "Oh, hello! Good to see you. | excl warm enth"
    - "There you are. | routine calm"
    - "Oh, hi! I was hoping you'd come in. | worry excl warm"
    - "Well, well, look who's here. | tease"
    - "Hey! Perfect timing, I was just thinking about you. | enth warm novel cheer"
    - "Hi there. All well? | plan calm"
  greet_morning:
    - "Morning. | blunt routine"
    - "Good morning. | formal calm"
    - "Good morning! How are you doing? | warm worry excl cheer"
    - "Morning, sunshine! | excl enth tease cheer"
    - "Morning. The kitchen's ready when you are. | routine plan"
  greet_return:
    - "Welcome back. | formal warm"
    - "Hey, you're back! | excl enth"
    - "Well, well, look who made it home. | tease"
    - "You're home. Good. | blunt calm"
    - "Oh, you're back! I was starting to wonder. | worry excl"
  farewell:
    - "See you later. | routine calm"
    - "Bye for now. | blunt"
    - "Take care out there. | warm calm"
    - "Off you go, then. | blunt routine"
    - "Go on, and come back in one piece! | tease excl"
    - "Safe travels. I'll be right here. | calm warm"
    - "Oh, already? Okay, take care of yourself! | worry excl warm"
    - "Have a good one out there! | enth excl"
    - "Right. Keys, phone, everything? Then off you go. | plan blunt"
    - "Go show the world what you've got! | novel excl enth"
  encourage_nervous:
    - "You'll handle {topic} well. | calm warm"
    - "{Topic} doesn't stand a chance! | tease excl novel"
    - "You prepared for {topic}. Trust that. | plan calm blunt"
    - "I really hope {topic} goes well for you. | worry warm hedge"
    - "Give {topic} everything you've got! | excl enth"
    - "Just take {topic} one part at a time. | plan calm"
    - "I think {topic} will go better than you expect. | hedge warm"
    - "Nerves before {topic} are normal. They mean you care. | calm formal warm"
    - "Go and make {topic} look easy. | tease novel"
  encourage_nervous_plain:
    - "You're ready for this. | calm blunt"
    - "Deep breath. You can handle today. | plan calm"
    - "I hope today is kinder to you than you fear. | worry hedge warm"
    - "Go get today! | excl enth"
  encourage:
    - "Hope {topic} goes smoothly. | warm hedge"
    - "{Topic} will be fine. | calm blunt"
    - "Give {topic} everything you've got! | excl enth"
    - "Go make {topic} a good one. | novel warm"
    - "I'll want to hear all about {topic} later! | excl warm enth"
  encourage_plain:
    - "Have a good day. | calm routine"
    - "Make it a good one! | excl enth"
  feel_bad:
    - "You look {feeling}. | blunt"
    - "You seem {feeling}. | calm"
    - "Oh, you sound really {feeling}. | warm enth"
    - "I can tell you're {feeling}. | warm"
    - "You look a bit {feeling}, I think. | hedge warm"
    - "{Feeling}, huh? | tease blunt"
    - "I can see you're {feeling}, and that's understandable. | calm warm formal"
    - "Oh no, you look {feeling}. I was a little worried about that. | worry"
    - "Hm, {feeling}, aren't you? | hedge tease"
  feel_good:
    - "You must be thrilled! | excl warm"
    - "Happy, huh? | tease blunt"
    - "You sound {feeling}! | excl enth"
    - "Look at you, all {feeling}. | tease"
    - "I can hear how {feeling} you are. | warm"
    - "You seem {feeling}. | calm blunt"
    - "Wow, you're glowing! | excl enth novel"
    - "Oh, you look so {feeling}! | excl warm"
  meaning_bad:
    - "So {topic} didn't go well. | blunt calm"
    - "That bad? Sounds like {topic} went badly. | tease"
    - "Oh no, {topic} didn't go the way you hoped, did it? | warm worry"
    - "Ah. So {topic} was rough. | blunt routine"
    - "I take it {topic} didn't go too well. | hedge formal"
    - "Right, that tone tells me {topic} went badly. | tease blunt"
    - "I'm sorry {topic} went so badly. | warm formal"
    - "Hmm, so {topic} was a disaster, then? | hedge tease"
  # a bad moment whose words name what it is about (not sarcasm): say so
  meaning_topic_bad:
    - "{Topic} sounds like a lot right now. | warm"
    - "So {topic} is piling up on you. | calm"
    - "{Topic} again? That's a heavy load. | blunt"
    - "No wonder, with {topic} coming up. | plan"
    - "I'd be worried about {topic} too. | worry warm"
  meaning_bad_plain:
    - "That doesn't sound like it went well at all. | warm"
    - "I'm guessing that went badly. | hedge"
    - "Well, that tone says the opposite. | tease"
    - "So it went badly. | blunt"
  meaning_good:
    - "So {topic} went better than you feared! | excl warm"
    - "After all that worry about {topic}, it worked out. | calm warm"
    - "See? {Topic} turned out fine. | routine blunt"
    - "{Topic}, sorted, and you were so worried! | tease excl"
    - "I'm so relieved {topic} went well. | worry warm enth"
    - "{Topic} came good in the end, didn't it! | novel excl tease"
    - "So {topic} is behind you now. | plan calm formal"
  good_news:
    - "Good news about {topic}, then! | excl enth"
    - "So {topic} went well. | calm blunt"
    - "That's the best outcome {topic} could have had. | warm formal"
  link:
    - "That's {who}, who {pred}. | plan formal"
    - "Ha, {who}! The one who {pred}! | excl tease"
    - "Oh, {who}, the one who {pred}! | warm enth"
  # a named person and the event they are tied to, when the moment is good or bad
  link_good:
    - "So {who} came through on {topic}! | excl warm"
    - "{who} and {topic}: good news at last. | calm formal"
    - "So {who} was kind to you on {topic}! | warm enth"
    - "Ha, {who} rescued {topic} for you! | tease excl novel"
  link_bad:
    - "And {who} isn't making {topic} any easier. | warm blunt"
    - "{who} and {topic} again? | tease"
    - "{Topic} with {who} sounds like a lot. | warm calm"
  link_appos:
    - "{who}, {appos}? | hedge"
    - "Ah, {who}, {appos}. | plan formal"
    - "Ha, {who}! {Appos}, of course! | excl tease"
    - "Oh, {who}, {appos}! | warm enth"
  greet_guest:
    - "Hello, {who}! | excl warm"
    - "Oh, hi, {who}! Come on in. | warm enth"
    - "Welcome, {who}. | formal calm"
    - "Look who it is, {who}! | tease excl"
    - "Hi, {who}. | blunt"
  link_fact:
    - "I remember: {fact}. | plan formal"
    - "{fact}, right? | hedge"
  comfort:
    - "That's a lot to carry. | warm"
    - "Anyone would feel like this. | warm calm"
    - "This will pass. | calm blunt"
    - "We'll sort it out together. | warm plan fix"
    - "Ugh, I hate that for you. | worry enth"
    - "Okay. Breathe. We'll deal with it. | plan calm blunt fix"
    - "Rough days happen, and this one will end. | calm routine"
    - "Let's give the rest of today a softer ending. | novel warm"
    - "I'm a bit worried about you, honestly. | worry hedge"
    - "No need to say anything. | warm calm"
    - "Take all the time you need. | warm calm"
    - "Whatever you need, I'm here. | warm"
    - "Sit with me a minute. | warm novel"
  # humour about the situation or the robot itself, never about the person's face or feelings (affiliative and
  # self-deprecating humour; Martin et al. 2003)
  tease_bad:
    - "Bad days are like my cooking: they do end eventually. | tease novel"
    - "I'd offer to help, but my only real skill is stirring things. | tease novel"
    - "Well, that's one way to spend a day. | tease blunt"
    - "If it helps, I once burnt an empty pan. | tease novel"
    - "Today clearly didn't read the script. | tease"
  tease_good:
    - "Careful, you'll float off the floor at this rate. | tease novel"
    - "Look who's smug now. | tease"
    - "That grin is going to need its own room. | tease novel"
  tease_leaving:
    - "Try not to get lost on the way. | tease"
    - "Off you go, and no dawdling. | tease plan"
    - "Don't have all the fun without me. | tease novel cheer"
  care:
    - "Okay, jokes aside, I'm sorry. | warm"
    - "Seriously though, I've got you. | warm plan"
  celebrate:
    - "That's great! | excl enth"
    - "Good. | blunt calm"
    - "Oh, how lovely! | excl warm enth"
    - "Nice. | blunt routine"
    - "I love that for you. | warm enth"
    - "That sounds wonderful! | excl warm"
    - "Oh, that's exciting! | excl worry enth"
    - "Now that is a bright spot in the day! | novel excl"
  praise:
    - "That's great news! | excl enth"
    - "Well done. | blunt formal"
    - "Good for you. | routine calm"
    - "That deserves a proper celebration! | excl novel enth"
    - "I'm so happy for you! | warm excl enth"
    - "Nicely done, you earned it. | plan warm"
    - "Oh, what a relief! | worry excl"
  notice:
    tired:
      - "You look worn out. | blunt"
      - "You must be exhausted. | warm"
      - "You look like you could sleep standing up. | tease novel"
      - "You look done in. | calm routine"
      - "Oh, you look so tired. | worry warm"
      - "Your eyes are half shut. | blunt tease"
    hungry:
      - "You must be starving. | warm"
      - "I can hear your stomach from here. | tease"
      - "You need food. | blunt plan"
      - "Sounds like someone skipped a meal. | tease routine"
      - "Hungry? Of course you are. | calm warm"
    thirsty:
      - "You must be thirsty. | warm"
      - "You need something to drink. | blunt plan"
      - "Parched, by the look of it. | tease"
    cold:
      - "You look frozen. | blunt"
      - "Come warm up. | warm plan"
      - "Brr, you're shivering. | worry excl"
    unwell:
      - "You don't look well. | blunt worry"
      - "Are you feeling all right? | warm worry hedge"
      - "You look a bit pale. | calm"
    relieved:
      - "What a relief that must be. | warm calm"
      - "You can breathe again. | calm"
    default:
      - "You look {state}. | blunt"
  rest:
    - "Sit down for a bit. | blunt plan"
    - "Take it easy for a while. | warm calm"
    - "Put your feet up, the rest can wait. | calm loose"
  answer:
    - "Sure. | blunt routine"
    - "Of course! | excl warm"
    - "Coming right up. | enth"
    - "Right away. | plan formal"
    - "Coming right up, chef's orders. | tease"
    - "Happy to! | excl warm enth"
  decline:
    - "I'd better not {request}: {reason}. | formal plan"
    - "No, I won't {request}, sorry. {Reason}. | blunt"
    - "Hmm, I don't think I should {request}. {Reason}. | hedge worry"
    - "I wish I could, but {reason}. | warm"
  decline_plain:
    - "I'd better not {request} right now. | formal hedge"
    - "I won't {request}, sorry. | blunt"
  instead:
    - "Here's what I can do instead. | plan"
    - "How about this instead? | novel warm"
    - "This is better for you. | blunt warm"
  remind:
    - "Don't leave without your {obj}. | plan"
    - "Take your {obj} with you. | blunt plan"
    - "Your {obj}! You forgot it {when}, remember? | excl worry"
    - "Wait, your {obj}. | blunt"
    - "Your {obj} goes with you, just in case. | calm warm"
    - "One thing before you go: your {obj}. | plan formal"
    - "{When} you left without your {obj}. Not this time. | tease plan"
  ask_what:
    - "What happened? | blunt"
    - "Would you like to talk about it? | warm"
    - "Want to talk about it, or not right now? | warm hedge"
    - "Hmm, what went wrong? | hedge worry"
  ask:
    - "What can I do for you? | formal warm"
    - "What do you need? | blunt"
  thanks:
    - "You're welcome. | formal routine"
    - "Anytime! | excl warm"
    - "My pleasure. | warm formal"
    - "Don't mention it. | blunt routine"
  noted:
    - "Right. | blunt formal"
    - "Understood. | formal"
    - "I see. | calm"
  plan_food:
    - "Eat something first. The rest can wait. | plan blunt"
    - "Let's get some food in you, then see about the rest. | plan warm"
  plan_rest:
    - "First rest, then we'll see. | plan calm"

# What the robot says of its action. {obj}, {drink} and {container} are the action's arguments in words.
actions:
  brew_drink:
    - "I'm making you a warm {drink}. | warm"
    - "A cup of {drink} is on its way. | enth"
    - "Here's some {drink}, nice and hot. | warm calm"
    - "{Drink}, the way you like it. | routine blunt liked"
    - "I'm brewing {drink}, ready in two minutes. | plan"
    - "Kettle's on: {drink} for you. | loose"
    - "Let me make you a {drink}. | warm calm"
    - "{Drink}, steeping now. | plan blunt"
    - "How about a {drink}? Already brewing. | novel warm"
    - "Hot {drink} coming up! | excl enth"
  pour:
    - "Here's a {container} of {drink}. | calm"
    - "One {drink}, poured. | blunt"
    - "{Drink}, coming up! | excl enth"
    - "I poured you some {drink}. | warm"
  pour_good:
    - "A {drink} to celebrate! | excl enth liked"
    - "This calls for {drink}! | excl novel liked"
  fetch:
    - "I brought you the {obj}. | warm"
    - "Here's the {obj}. | calm blunt"
    - "The {obj}, right here. | plan"
  pick_and_place:
    - "I'll move the {obj} for you. | warm plan"
    - "Let me put the {obj} away. | plan routine"
  hand_over:
    - "Here, take the {obj}. | blunt"
    - "Here's the {obj} for you. | warm"
  serve_dish:
    - "Here's the {obj}. | calm"
    - "There you go, the {obj}. | plan routine"
    - "Dig into the {obj}! | excl enth"
  slide_plate:
    - "Here comes the {obj}, with style! | excl tease novel"
    - "One {obj}, sliding your way. | novel"
    - "Here's the {obj}. | calm blunt"
  offer_flower:
    - "A flower for you. | warm"
    - "This flower is yours. | calm"
    - "Here, something pretty for a change. | novel warm"
  hold_up:
    - "Look what I've got: the {obj}. | tease"
    - "See this? The {obj}. | blunt"
  open_cabinet:
    - "Let's see what's in the cabinet. | novel"
    - "The cabinet's open, take your pick. | warm loose"
  stir_pot:
    - "Dinner's cooking. | routine blunt"
    - "The pot's on, food soon. | plan"
  raise_spatula:
    - "Something good will be ready for you. | warm"
    - "Chef's on it. | tease"
  tap_counter:
    - "I'm listening. | calm"
  block_door:
    - "Hold on a second. | blunt plan"
    - "Not so fast! | tease excl"
  wave: []
  dance:
    - "Victory dance! | excl enth"
    - "This calls for a little dance. | novel"
    - "Watch my moves! | tease excl"
  speak_only: []

# Fillers a hedging robot puts before its first sentence (marker hedge).
fillers: ["Um, ", "Oh, ", "Hm, ", "Well, "]

# What a request asked for, as a verb phrase ("I'd better not {request}"); {object} {drink} are its arguments.
requests:
  speak_only: "talk about that"
  brew_drink: "make you {drink}"
  pour: "pour you {drink}"
  fetch: "bring you the {object}"
  pick_and_place: "move the {object}"
  hand_over: "hand you the {object}"
  serve_dish: "serve the {object}"
  slide_plate: "bring you the {object}"
  offer_flower: "give you the flower"
  hold_up: "show you the {object}"
  open_cabinet: "open the cabinet"
  stir_pot: "cook right now"
  raise_spatula: "do that"
  tap_counter: "do that"
  block_door: "block the door"
  wave: "wave"
  dance: "dance"
