# The rule reader of her reaction (robochar/experiments/reaction_judge.py; rubric in docs/reactions.md).
# Version 1: written from the rubric and general English, then checked on the labelled `dev` part of
# data/judging/reactions/ only. `test` and `written` are scored once with it.
# Every entry is a phrase matched on word boundaries, case-insensitively, "*" at the end of a word matching any
# ending ("laugh*" matches laughs, laughing), "~" standing for one to three words ("some ~ would be nice").
# Cues are her visible reaction; words are what she says.
version: 1
cues_worse:        # a visible sign that the answer did not help or made it worse
  - annoyed
  - disappointed
  - confused
  - irritat*
  - less happy
  - frown*
  - scowl*
  - sigh*
  - rolls her eyes
  - rolls his eyes
  - rolls their eyes
  - upset
  - hurt
  - glar*
  - winc*
  - grimac*
  - crosses her arms
  - unimpressed
  - puzzled
  - taken aback
  - tense*
  - stiffens
  - deflat*
  - sulk*
  - fed up
cues_better:       # a visible sign that it helped or pleased her
  - happier
  - relieved
  - less concerned
  - calmer
  - relax*
  - smil*
  - grin*
  - beam*
  - laugh*
  - chuckl*
  - giggl*
  - brighten*
  - lights up
  - light up
  - cheers up
  - cheered up
  - delighted
  - pleased
  - at ease
words_reject:      # she rejects or corrects what she got, or says she wanted something else
  - don't like
  - do not like
  - didn't like
  - can't stand
  - cannot stand
  - gone off
  - rather have
  - i'd rather
  - i would rather
  - i prefer
  - prefer
  - next time
  - not what i meant
  - not what i asked
  - forget it
  - whatever
  - could do with
  - could really do with
  - no thanks
  - no, thanks
  - no thank you
  - not for me
  - i wanted
  - i asked for
  - instead
  - wrong
  - not really
  - ugh
  - seriously?
  - off it
  - not in the mood
  - don't want
  - do not want
  - not now
  - some ~ would be nice   # dev: a wish for something she did not get
  - not happy              # dev
  - doesn't help
  - not helpful
words_welcome:     # she welcomes what she got or what was said
  - thank you
  - thanks
  - love
  - loving
  - favourite
  - favorite
  - helps
  - helped
  - perfect
  - lovely
  - delicious
  - just what i needed
  - exactly what
  - read my mind
  - the best
  - yum*
  - ha
  - haha*
  - great
  - wonderful
  - so glad
  - so kind
  - sweet of you
  - appreciate*
  - you're a star
  - brilliant
  - amazing
  - nice one
  - good one
  - so happy               # dev
# A reply made only of these words is bare politeness: no sign either way.
bare_polite: ["thanks", "thank", "you", "ok", "okay", "sure", "yeah", "yes", "fine", "alright", "right", "i", "guess", "hm",
              "hmm", "mm", "well", "oh", "so"]
# A welcome phrase within `negation_window` words after one of these is not a welcome ("not great", "don't love").
negators: ["not", "no", "never", "n't", "don't", "doesn't", "didn't", "isn't", "wasn't", "can't", "won't", "hardly"]
negation_window: 3
