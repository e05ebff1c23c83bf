# Phrases the character composes its speech and thought from when the LLM's text fails validation (it echoes the
# prompt's instructions, is JSON debris, or is too short to be an answer), and every turn for the structure-only
# reference robot. One set for every robot. Used by robochar.expression and its sentence planner robochar.expression.plan.
# Fields in {braces}: {speaker}, {drink}, {object}, {container}, {style}, {times} (the action's arguments, in words).
version: 1

# Opening line by the robot's emotion family (robochar.emotion.EMOTION_PAD): used only by a caller that gives the
# family and nothing perceived of the person (the planner's `speech.acts` are used otherwise); the disappointment and
# amusement lines are never used there, since nothing perceived supports them.
openers:
  concern: ["That sounds hard, {speaker}.", "I can see this is weighing on you, {speaker}."]
  distress: ["Oh no, {speaker}. That sounds rough."]
  fear: ["Hold on, {speaker}. Let's take this slowly."]
  disappointment: ["That is a letdown, {speaker}."]
  remorse: ["I'm sorry, {speaker}."]
  anger: ["That isn't fair to you, {speaker}."]
  joy: ["That's wonderful, {speaker}!"]
  happy_for: ["I'm so happy for you, {speaker}!"]
  hope: ["You can do this, {speaker}."]
  relief: ["What a relief, {speaker}."]
  satisfaction: ["Good. That went the way it should, {speaker}."]
  pride: ["I knew you had it in you, {speaker}."]
  gratitude: ["Thank you, {speaker}."]
  amusement: ["Well, {speaker}, that's one way to put it."]
  neutral: ["I hear you, {speaker}."]

# What the robot says about what it does, by action: a list, or a mapping from the moment (robochar.expression.plan:
# default, leaving, greeting, good, bad) to a list; "default" is used where a moment has no lines of its own.
actions:
  speak_only:
    default: ["I'm here if you need me."]
    leaving: ["I'll be here when you're back."]
    greeting: ["What's the plan today?"]
    good: ["Tell me everything!"]
  brew_drink:
    default: ["I'm making you a warm cup of {drink}."]
    leaving: ["Have a quick cup of {drink} before you go."]
  pour: ["Here, a {container} of {drink} for you."]
  fetch: ["I brought you the {object}."]
  pick_and_place: ["Let me move the {object} for you."]
  hand_over:
    default: ["Here, take the {object}."]
    leaving: ["Here, take the {object} with you."]
  serve_dish:
    default: ["Here, the {object} is ready for you."]
    bad: ["Here, the {object} is ready. Eat something first."]
    leaving: ["Here, the {object}. Take a bite before you go."]
  slide_plate:
    default: ["Here, the {object} is for you."]
    leaving: ["Here, the {object}. A bite before you go."]
  offer_flower: ["This flower is for you."]
  hold_up: ["Look what I have here: the {object}."]
  open_cabinet: ["Let's see what's in the cabinet."]
  stir_pot:
    default: ["Dinner is on its way."]
    leaving: ["Dinner will be ready when you're back."]
  raise_spatula: ["I'll have something good ready for you."]
  tap_counter: ["I'm listening."]
  block_door:
    default: ["Wait a second."]
    leaving: ["Wait a second before you go."]
  wave:
    default: ["See you soon!"]
    greeting: ["Good to see you!"]
  dance:
    default: ["Let's dance!"]
    good: ["This calls for a celebration!"]

# The sentence planner (robochar.expression.plan): the composed speech's content is a dialogue act chosen from the moment
# (the person's words, their perceived emotion, valence and sarcasm), the chosen action, what was asked and what is
# remembered (the grounding), and the personality's way of speaking. Every line is a whole sentence; fields are
# filled with clean words only ({speaker}, the action's arguments, {request}, {reason}, {object}, {when}).
speech:
  # The person's words that make the moment a greeting (at the start of the words) or a leave-taking (anywhere).
  greeting_words: [hi, hello, hey, good morning, good afternoon, good evening, morning, howdy, hiya]
  leaving_words: [time to go, i'll be back, i will be back, heading out, head out, see you, bye, goodbye, gotta go,
                  got to go, have to go, off to, leaving now, i'm off, i am off, wish me luck]
  # The personality's way of speaking, from the words of its profile (most matches wins; ties in this order).
  styles:
    tease: [tease, teasing, teases, joke, jokes, humorous, witty, sarcastic, playful, banter, mean]
    practical: [practical, structured, efficient, plain, concrete, step, steps, logically, predictable]
    warm: [warm, warms, gentle, empathetic, reassuring, comforts, kind, caring]
  # Perceived emotions for which a disappointment phrase fits (with a negative valence only).
  disappointment_emotions: [disappointed, disappointment]
  acts:
    # The moment is bad: by the perceived emotion ("default" for any other).
    comfort:
      stressed: ["That sounds like a lot, {speaker}.", "That's a heavy load, {speaker}."]
      nervous: ["It's okay to be nervous, {speaker}."]
      disappointed: ["That's a real letdown, {speaker}. I'm sorry."]
      frustrated: ["That sounds frustrating, {speaker}."]
      annoyed: ["That sounds annoying, {speaker}."]
      confused: ["Let's sort it out together, {speaker}."]
      embarrassed: ["Don't worry about it, {speaker}. It happens to everyone."]
      gloomy: ["I'm sorry you're feeling low, {speaker}."]
      default: ["That sounds hard, {speaker}.", "I can see this is weighing on you, {speaker}."]
    # Sarcasm was perceived: the words are read as their opposite.
    comfort_sarcasm:
      disappointed: ["That doesn't sound like it went well, {speaker}. What a letdown."]
      default: ["That doesn't sound great at all, {speaker}."]
    # The person is leaving.
    farewell:
      nervous: ["Good luck, {speaker}. You're more ready than you think."]
      stressed: ["Good luck, {speaker}. One thing at a time."]
      bad: ["Take care, {speaker}. It will be all right."]
      good: ["Have fun, {speaker}!"]
      default: ["See you later, {speaker}."]
    # The moment is good.
    celebrate:
      excited: ["That's fantastic news, {speaker}!", "How exciting, {speaker}!"]
      relieved: ["What a relief, {speaker}!"]
      grateful: ["Anytime, {speaker}."]
      amused: ["Ha, good one, {speaker}!"]
      default: ["That's wonderful, {speaker}!"]
    # A playful personality's jab, by moment; on a bad, sarcastic or leaving moment it is always followed by care.
    tease:
      good: ["Look at you, showing off!"]
      neutral: ["Oh, {speaker}, always keeping me busy."]
      greeting: ["Well, look who's here!"]
      bad: ["Look at that frown, {speaker}. It doesn't suit you."]
      sarcastic: ["Well, {speaker}, that's one way to put it."]
      leaving: ["Look at you, {speaker}, all serious."]
    care:
      bad: ["But I've got you."]
      sarcastic: ["Come on, I've got you."]
      leaving: ["Good luck. You've got this."]
    # A closing line of the personality's way on a bad moment (after the action).
    closing:
      warm: ["I'm right here with you."]
      practical: ["One thing at a time."]
    greet:
      default: ["Hi, {speaker}!", "Hello, {speaker}!"]
    acknowledge:
      default: ["I hear you, {speaker}."]
    # A bodily state perception read (data/perception/situation.yaml's states), said after the opening act.
    notice:
      tired: ["You look worn out, {speaker}.", "You look tired, {speaker}."]
      hungry: ["You must be hungry, {speaker}."]
      thirsty: ["You must be thirsty, {speaker}."]
      cold: ["You look cold, {speaker}."]
      unwell: ["You don't look well, {speaker}."]
      relieved: ["That must be a relief, {speaker}."]
      default: ["I can see that, {speaker}."]
    # A bad or sarcastic moment and no memory retrieved: the robot does not know what happened.
    ask_what:
      default: ["What happened, {speaker}?", "Do you want to tell me what happened, {speaker}?"]
    # Nothing is known of the moment and the robot only speaks.
    ask:
      default: ["What can I do for you, {speaker}?"]
    # A request followed, or not followed (with and without the reason).
    answer:
      default: ["Sure, {speaker}."]
    alternative:
      reason: ["I can't {request} right now, {speaker}: {reason}."]
      default: ["I can't {request} right now, {speaker}."]
    alternative_offer:
      default: ["Here's what I can do instead."]
    # A remembered object (the grounding's memory).
    remind:
      when: ["Don't forget your {object}. Remember {when}?"]
      default: ["Don't forget your {object}."]
  # What a request asked for, as a verb phrase (for "I can't {request} right now").
  requests:
    speak_only: "talk about that"
    brew_drink: "make you {drink}"
    pour: "pour you some {drink}"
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

# The robot's emotion family as an adjective phrase for the composed thought ("This makes me feel strongly concerned");
# {speaker} is the person.
feelings:
  concern: "concerned"
  distress: "distressed"
  fear: "worried"
  disappointment: "disappointed"
  remorse: "sorry"
  anger: "angry"
  joy: "glad"
  happy_for: "happy for {speaker}"
  hope: "hopeful"
  relief: "relieved"
  satisfaction: "satisfied"
  pride: "proud"
  gratitude: "grateful"
  amusement: "amused"
  neutral: "calm"

# The simulated person's line when the LLM's words for her stay unusable after the repairs (robochar.experiments.
# human_words.compose_words, marked utterance_provenance: composed). Keyed by the kind of her reaction: the robot
# showed it misread her, annoyed her, her valence fell, stayed or rose (better/same, when she was down or up).
# Written generically for any person, not from the paper's transcripts.
reactions:
  misread: ["Wait, no. That's not what I meant at all."]
  annoyed: ["Seriously? Forget it."]
  worse: ["Okay. Whatever."]
  same_down: ["Yeah. I guess."]
  same_up: ["Yeah, okay."]
  better_down: ["Thanks. That actually helps a bit."]
  better_up: ["Ha, yes! Thank you!"]
