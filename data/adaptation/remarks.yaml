# What a person of the adaptation experiment says about what the robot handed, served or showed her, after her
# reaction's words (robochar.experiments.world.adaptation_person.AdaptationPerson.remark). The simulator composes the line
# from her hidden profile; the robot only hears it, as her words. Everyday English written from the four categories
# below before any run that used it (after reading runs without it), by someone who knew the robot's reflection
# patterns: some lines state a preference in a way they read ("I prefer coffee"), some do not ("I'd rather have
# coffee"), as people do.
#
#   {x}: what she got (a drink or food of the kitchen);  {y}: what she would rather have (the drink or food of the
#   same kind that she likes most that day);  {X}, {Y}: the same, capitalised.
#
# How often she says one (except `disliked` and `gone_off`, said every time): the profile's `remarks` share.
disliked:            # she got something she dislikes
  - "I don't like {x}."
  - "Oh no, {x}. I really don't like {x}."
  - "Sorry, I can't stand {x}."
gone_off:            # she got something she liked before and dislikes now
  - "I've gone off {x}. I don't like {x}, not any more."
  - "Hm, {x}. I don't really like {x} these days."
liked:               # she got something she likes
  - "Oh, {x}. I love {x}."
  - "Mm, {x}. Thank you."
  - "{X} is my favourite."
rather:              # she got a drink or food she neither likes nor dislikes
  - "Thanks, but I prefer {y}."
  - "Hm. I'd rather have {y}."
  - "OK. Next time {y}, please. I like {y}."
want:                # the situation called for a drink or food and she got none
  - "I could really do with some {y}."
  - "Some {y} would be nice. I love {y}."
