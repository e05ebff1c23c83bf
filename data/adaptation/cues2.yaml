# Second, independently written set of the simulated person's visible cues
# (what the robot sees of her after it acted), written as stage-cue sentence
# fragments that start with a verb phrase.
# Written by a helper session on 2026-12-25 that had read neither the robot's
# code nor the first remarks file (remarks.yaml); it was given only the
# category list and the placeholder format.
#
# Placeholders (used in the remarks files; none are used here):
#   {x}  what she got (a drink or food of the kitchen, e.g. "coffee", "toast")
#   {y}  what she would rather have (the drink or food of the same kind she
#        likes most that day)
#   {X}, {Y}  the same, capitalised (for the start of a sentence)
#
# Every cue ends with a full stop. A disengaged_suffix entry is meant to
# replace that final full stop (e.g. "Looks slightly deflated" +
# ", then goes back to her book."), so every cue reads well with one.

confused_then_irritated:
  - "Frowns, puzzled, then looks irritated."
  - "Tilts her head in confusion, then sighs sharply."
  - "Blinks as if unsure what was meant, then narrows her eyes."
  - "Looks baffled for a moment, then visibly annoyed."
  - "Raises an eyebrow, then presses her lips together in irritation."
  - "Gives a confused half-laugh that turns into an exasperated huff."
  - "Stares blankly, then shakes her head with a flash of annoyance."
  - "Squints as though trying to work out what just happened, then rolls her eyes."
  - "Mutters 'what?' under her breath, then scowls."

annoyed_but_amused:
  - "Rolls her eyes but can't quite hide a smile."
  - "Sighs, then lets out a reluctant laugh."
  - "Shakes her head with a wry grin."
  - "Looks exasperated, though the corners of her mouth twitch."
  - "Snorts, half annoyed and half amused."
  - "Gives an eye-roll that ends in a chuckle."
  - "Tuts, but with a twinkle in her eye."
  - "Groans theatrically, then smirks."
  - "Folds her arms in mock outrage, grinning."

annoyed_and_disappointed:
  - "Sighs heavily and looks even more put out."
  - "Slumps, looking more fed up than before."
  - "Lets her face fall further, clearly let down again."
  - "Presses a hand to her forehead, more frustrated than ever."
  - "Looks thoroughly disappointed and noticeably crosser."
  - "Exhales hard through her nose, mouth set in a tight line."
  - "Goes quiet with a deepening frown."
  - "Shakes her head slowly, looking both irritated and let down."
  - "Mutters something bitter and avoids eye contact."

less_happy:
  - "Loses a little of her smile."
  - "Looks slightly deflated."
  - "Gives a small, polite smile that doesn't reach her eyes."
  - "Seems a touch less cheerful than a moment ago."
  - "Pauses, a flicker of disappointment crossing her face."
  - "Shrugs, the brightness gone from her expression."
  - "Goes a little flat, her earlier good mood dimmed."
  - "Purses her lips slightly, less upbeat than before."
  - "Answers in a quieter, cooler voice."

relieved:
  - "Looks relieved, her whole face softening."
  - "Lets out a long breath and relaxes visibly."
  - "Drops her shoulders as the tension drains away."
  - "Breaks into a grateful smile."
  - "Sighs with relief and brightens up."
  - "Unclenches her jaw and smiles properly for the first time."
  - "Closes her eyes for a second, clearly relieved."
  - "Beams, the earlier frustration gone."
  - "Laughs softly, sounding hugely relieved."

less_concerned:
  - "Looks a little less worried."
  - "Relaxes slightly, though not completely."
  - "Softens a bit, the frown easing."
  - "Nods, somewhat mollified."
  - "Seems a bit calmer, if still not entirely pleased."
  - "Lets out a small breath, a touch less tense."
  - "Unfolds her arms, looking partly reassured."
  - "Gives a faint, tentative smile."
  - "Eases up a little, her voice less sharp."

still_concerned:
  - "Still looks troubled."
  - "Keeps frowning, no happier than before."
  - "Remains tense, her expression unchanged."
  - "Looks just as unhappy as a moment ago."
  - "Sighs, still clearly bothered."
  - "Stays tight-lipped and worried."
  - "Glances away, still visibly uneasy."
  - "Shows no sign of cheering up."
  - "Rubs her temple, still looking concerned."

happier:
  - "Brightens noticeably."
  - "Smiles more broadly."
  - "Looks even more pleased than before."
  - "Perks up, her eyes lighting up."
  - "Grins, clearly delighted."
  - "Hums cheerfully, in an even better mood."
  - "Lights up with a warm smile."
  - "Laughs, sounding genuinely happy."
  - "Gives an appreciative nod and a big smile."

remains_happy:
  - "Still looks content."
  - "Carries on smiling."
  - "Stays relaxed and cheerful."
  - "Seems as happy as before."
  - "Nods pleasantly, in the same good mood."
  - "Keeps her easy, contented expression."
  - "Remains at ease, humming quietly."
  - "Looks perfectly comfortable, unchanged."
  - "Smiles calmly, unbothered."

disengaged_suffix:
  - ", then turns back to her phone."
  - ", then goes back to her book."
  - ", then wanders off to another room."
  - ", then opens her laptop and tunes out."
  - ", then gazes out of the window, lost in thought."
  - ", then pops her earbuds back in."
  - ", then goes back to scrolling without another word."
  - ", then busies herself with something else."
