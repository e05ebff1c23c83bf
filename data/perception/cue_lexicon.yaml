# Cue lexicon for robochar.perception: words of non-verbal cue descriptions ("Looks concerned and speaks in a dry and
# flat voice.") that a sentence-sentiment lexicon such as VADER scores as 0. Patterns match whole words,
# case-insensitively; a trailing * matches any ending ("stress*" matches stressed, stressful). Phrases are allowed.
#
#   emotions:   pattern -> the felt emotion (a category of data/perception/emotions.yaml) the cue signals.
#   signals:    communicative gestures that carry a *message* valence like words do (a thumbs-up says "good" whatever
#               the face says); they join the words' channel, so a thumbs-up with a frown is a channel mismatch.
#   tones:      delivery markers: valence and arousal shifts and a sarcasm-tone weight (flat, dry, deadpan delivery of
#               positive words is the classic sarcasm cue).
#   arousal:    loudness / energy markers that move arousal only.
#   modifiers:  diminishers (the next emotion term counts `weight` times and the rest of its mass moves to the
#               `improving` or `worsening` category), intensifiers (a factor on the next term), and sequence markers
#               (terms after them, the later state, count `weight` times).
version: 1
emotions:
  happy: [happy, happier, happily, happiness, joy*, cheerful, glad, delighted, content, smil*, beam*, pleased]
  excited: [excit*, thrill*, ecstatic, enthusias*, elated, overjoyed, pumped, energetic]
  relieved: [reliev*, relief, reassur*, relax*, calmer, at ease, soothed]
  grateful: [grateful, thankful, thank*, appreciat*, touched, moved]
  amused: [amus*, chuckl*, laugh*, grin*, smirk*, entertain*, giggl*, playful*]
  surprised: [surpris*, astonish*, shock*, startl*, gasp*, stunned, amazed]
  neutral: [neutral, expressionless, composed, blank]
  disappointed: [disappoint*, sad, sadly, sadness, downcast, deflat*, dejected, let down, unhappy, gloomy, disengag*,
                 withdrawn, defeated, crestfallen, miserable]
  frustrated: [frustrat*, exasperat*, angry, anger, angrily, fed up, upset, furious, mad, fuming]
  annoyed: [annoy*, irritat*, grump*, peeved, frown*, scowl*, huff*, glar*]
  stressed: [stress*, overwhelm*, concern*, worr*, tense, strain*, pressured, burdened, distress*, frazzled]
  nervous: [nervous*, anxious*, anxiety, uneas*, fidget*, apprehensive, jitter*, restless, scared, afraid, fear*]
  confused: [confus*, puzzl*, bewilder*, perplex*, baffl*]
  embarrassed: [embarrass*, sheepish*, blush*, asham*, awkward*]
  determined: [determin*, resolute, resolve*, motivat*, focused]
signals:
  "thumbs up": 0.6
  "thumbs-up": 0.6
  "clap*": 0.5
  "applau*": 0.5
  "nods*": 0.3
  "high five": 0.6
  "thumbs down": -0.6
  "thumbs-down": -0.6
  "shakes her head": -0.3
  "shakes his head": -0.3
tones:
  flat:      {valence: -0.2, arousal: -0.5, sarcasm: 1.0}
  dry:       {valence: -0.1, arousal: -0.3, sarcasm: 1.0}
  monoton*:  {valence: -0.2, arousal: -0.5, sarcasm: 1.0}
  deadpan:   {valence: -0.1, arousal: -0.4, sarcasm: 1.0}
  sarcas*:   {valence: -0.3, arousal: 0.0, sarcasm: 1.5}
  ironic*:   {valence: -0.2, arousal: 0.0, sarcasm: 1.2}
  "rolls her eyes": {valence: -0.3, arousal: 0.1, sarcasm: 0.8}
  "rolls his eyes": {valence: -0.3, arousal: 0.1, sarcasm: 0.8}
  sigh*:     {valence: -0.2, arousal: -0.3, sarcasm: 0.3}
  speechless: {valence: -0.2, arousal: -0.2, sarcasm: 0.0}
arousal:
  "yell*": 0.4
  "shout*": 0.4
  "scream*": 0.5
  "raised voice": 0.3
  "loud*": 0.3
  "whisper*": -0.3
  "quiet*": -0.3
  "softly": -0.2
modifiers:
  diminishers: [less, "no longer", not, "a bit less", hardly]
  diminisher_weight: 0.25
  improving: relieved
  worsening: disappointed
  intensifiers: [more, very, really, still, so, extremely, even]
  intensifier_weight: 1.3
  sequence: [then, but, "and then", finally]
  sequence_weight: 1.6
