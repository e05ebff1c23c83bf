# Phrases the character composes its speech and thought from when the LLM's text fails validation (it echoes the
# prompt's instructions, is JSON debris, or is too short to be an answer), and every turn for the structure-only
# reference robot. One set for every robot: without emotion the "neutral" opener is used. Used by robochar.expression.
# Fields in {braces}: {speaker}, {drink}, {object}, {style}, {times} (the action's arguments, in words).
version: 1

# Opening line by the robot's emotion family (robochar.emotion.EMOTION_PAD), said to the person.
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

# What the robot says about what it does, by action.
actions:
  speak_only: ["I'm here if you need me."]
  brew_drink: ["I'm making you a warm cup of {drink}."]
  pour: ["Here, a glass of {drink} for you."]
  fetch: ["I brought you the {object}."]
  pick_and_place: ["Let me move the {object} for you."]
  hand_over: ["Here, take the {object}."]
  serve_dish: ["Dinner's ready. Eat something first."]
  slide_plate: ["Here, the {object} is for you."]
  offer_flower: ["This flower is for you."]
  hold_up: ["Look what I have here."]
  open_cabinet: ["Let's see what's in the cabinet."]
  stir_pot: ["Dinner is on its way."]
  raise_spatula: ["I'll have something good ready for you."]
  tap_counter: ["I'm listening."]
  block_door: ["Wait a second before you go."]
  wave: ["See you soon!"]
  dance: ["This calls for a celebration!"]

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
