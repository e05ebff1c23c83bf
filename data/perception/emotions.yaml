# Human emotion categories that robochar.perception reads from words and non-verbal cues.
#
#   valence, arousal: the category's centre on Russell's circumplex, each in [-1, 1] (approximate placements after
#                     Russell 1980 and the Warriner et al. 2013 norms of the category word, rescaled).
#   definition:       what the category means (also embedded as a prototype: the cue's similarity to the meaning).
#   prototypes:       short cue-style phrases for zero-shot similarity with MiniLM embeddings. They are written
#                     generically (how a person looks, sounds or acts), not copied from the paper's appendix, which is
#                     the evaluation set (data/perception/appendix_cues.yaml).
version: 1
emotions:
  happy:
    definition: "pleasure and contentment with how things are"
    valence: 0.8
    arousal: 0.35
    prototypes: ["Smiles warmly and looks happy.", "Looks cheerful and content.", "Beams with joy.", "Laughs happily."]
  excited:
    definition: "high-energy eagerness or joy about something good happening or about to happen"
    valence: 0.8
    arousal: 0.9
    prototypes: ["Jumps up and down, thrilled.", "Shouts with excitement.", "Talks fast, full of energy and enthusiasm.",
                 "Looks ecstatic."]
  relieved:
    definition: "the release of tension when a worry or threat is over"
    valence: 0.5
    arousal: -0.35
    prototypes: ["Sighs with relief and relaxes.", "Looks relieved, the tension leaves her shoulders.",
                 "Looks calmer and less worried.", "Breathes out, reassured."]
  grateful:
    definition: "warm thankfulness toward someone for a kindness"
    valence: 0.7
    arousal: 0.1
    prototypes: ["Looks thankful and touched.", "Smiles gratefully.", "Feels appreciated and cared for.",
                 "Looks moved by the kind gesture."]
  amused:
    definition: "finding something funny or entertaining"
    valence: 0.6
    arousal: 0.4
    prototypes: ["Chuckles and rolls her eyes playfully.", "Grins, amused.", "Laughs at the joke.",
                 "Smirks, entertained."]
  surprised:
    definition: "a sudden reaction to something unexpected"
    valence: 0.2
    arousal: 0.75
    prototypes: ["Looks surprised, eyes wide.", "Gasps in surprise.", "Looks astonished.", "Is caught off guard."]
  neutral:
    definition: "no marked emotion; ordinary, even behaviour"
    valence: 0.0
    arousal: -0.1
    prototypes: ["Looks calm and neutral.", "Speaks in an ordinary tone.", "Shows no particular expression.",
                 "Looks composed."]
  disappointed:
    definition: "sadness at a hope or expectation not met; low, deflated, sorrowful"
    valence: -0.6
    arousal: -0.4
    prototypes: ["Looks disappointed and downcast.", "Slumps her shoulders, let down.", "Looks sad and deflated.",
                 "Speaks quietly, dejected."]
  frustrated:
    definition: "anger at being blocked from a goal; strong, outwardly directed"
    valence: -0.65
    arousal: 0.6
    prototypes: ["Looks frustrated and fed up.", "Clenches her jaw in frustration.", "Throws her hands up, exasperated.",
                 "Looks angry and upset."]
  annoyed:
    definition: "mild irritation or impatience at something bothersome"
    valence: -0.45
    arousal: 0.45
    prototypes: ["Looks annoyed and irritated.", "Rolls her eyes in irritation.", "Frowns, mildly annoyed.",
                 "Sounds grumpy."]
  stressed:
    definition: "feeling under pressure, with too many demands and too little time"
    valence: -0.6
    arousal: 0.7
    prototypes: ["Looks stressed and overwhelmed.", "Looks worried and tense.", "Rubs her temples under pressure.",
                 "Looks burdened and strained."]
  nervous:
    definition: "apprehension or unease about something coming; fear of how it will go"
    valence: -0.45
    arousal: 0.65
    prototypes: ["Looks nervous and fidgets.", "Looks anxious and uneasy.", "Bites her lip, apprehensive.",
                 "Seems jittery and on edge."]
  confused:
    definition: "not understanding; uncertain what something means or what to do"
    valence: -0.2
    arousal: 0.3
    prototypes: ["Looks confused and puzzled.", "Tilts her head, bewildered.", "Frowns in confusion.",
                 "Seems lost and unsure what was meant."]
  embarrassed:
    definition: "self-conscious discomfort at having been seen to err or at attention"
    valence: -0.3
    arousal: 0.4
    prototypes: ["Looks embarrassed and blushes.", "Looks sheepish.", "Covers her face, a bit ashamed.",
                 "Laughs awkwardly, embarrassed."]
  determined:
    definition: "firm resolve to do something despite difficulty"
    valence: 0.3
    arousal: 0.5
    prototypes: ["Looks determined and focused.", "Sets her jaw with resolve.", "Looks motivated and ready.",
                 "Straightens up, resolute."]
