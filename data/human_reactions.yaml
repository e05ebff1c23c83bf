# The simulated person's fallback words (robochar.experiments.world.human_words.compose_words), kept apart from the robot's
# speech generator (data/voice.yaml): the evaluator's side of the house. Moved here from data/expression.yaml.
version: 1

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
