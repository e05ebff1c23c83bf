# How robochar's fifteen perceived-emotion categories (data/perception/emotions.yaml) relate to MELD's seven emotions
# (anger, disgust, fear, joy, neutral, sadness, surprise). Written from the categories' definitions (the ones in
# data/perception/cue_testset.yaml's header), not from MELD data:
#   joy covers the pleasant categories; anger the outward, goal-blocked ones; fear apprehension and pressure;
#   sadness loss and let-down, and self-conscious hurt; neutral the states without marked feeling (resolve,
#   puzzlement); disgust has no category of its own and shares annoyed with anger.
# Used two ways: (1) the words head's MELD probabilities are spread over robochar's categories (each MELD emotion's
# mass split among the categories listed under it in proportion to the words' own lexicon/prototype reading, equally
# where that reading gives them nothing); (2) evaluation on MELD maps robochar's top category to
# the first MELD emotion that lists it (the coarse seven-emotion score).
version: 1
meld_to_categories:
  anger: [frustrated, annoyed]
  disgust: [annoyed]
  fear: [nervous, stressed]
  joy: [happy, excited, amused, grateful, relieved]
  neutral: [neutral, determined, confused]
  sadness: [disappointed, embarrassed]
  surprise: [surprised]
