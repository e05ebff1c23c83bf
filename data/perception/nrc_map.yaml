# NRC emotion (Plutchik's eight, as in the NRC Word-Emotion Association Lexicon) -> robochar categories of
# data/perception/emotions.yaml that it covers, written from the categories' definitions (one line per NRC emotion,
# never per cue). Each NRC emotion's mass is split equally among its categories.
version: 1
nrc_to_categories:
  joy: [happy, amused, excited]
  trust: [grateful, relieved]
  anticipation: [excited, determined, nervous]
  surprise: [surprised]
  sadness: [disappointed]
  anger: [frustrated, annoyed]
  disgust: [annoyed]
  fear: [nervous, stressed]
