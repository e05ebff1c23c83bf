# The robot's emotion family as words for the composed thought (robochar.expression.compose_thought). The speech
# generator's wordings are data/voice.yaml; the simulated person's fallback words are data/human_reactions.yaml.
version: 1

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
