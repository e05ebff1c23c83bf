# A held-out hidden profile of the adaptation experiment (format: data/adaptation/README.md). Never shown to the robot.
# Written blind to the robot's code (only the README, the two example profiles and the kitchen's object lists were
# read); it runs as a held-out person, unlike mara.yaml and jonas.yaml.
id: ines
name: Ines
persona: "Ines, 68, a retired hospital nurse; soft-spoken and slow to speak, polite, says little, hates being rushed or fussed over."
needs: [a proper warm meal, patience, someone simply nearby when she is low]
likes: [jasmine_tea, plate, toast]
also_likes: [miso soup]           # liked, but not in the kitchen: a word that only her profile holds
dislikes: [coffee, snack_box, ice_cream_bowl]
comfort:
  style: quiet_company            # someone staying near her without a fuss works on her when she is down
  actions: [speak_only, tap_counter]
  words: [i'm here, no rush, sit with you]
helpful: [take your time, thank you, gently]
annoying: [hurry, cheer up, party, loud, joke]
routine:                          # weekday -> kinds of situation that happen that day (day 1 is a Monday)
  mon: [morning]
  tue: [request]
  wed: [home_bad]
  sat: [visitor, meal]
change: {day: 13, stops_liking: jasmine_tea, starts_liking: lemonade}   # a hot spell: off hot tea, onto cold lemonade
engagement: 0.4
