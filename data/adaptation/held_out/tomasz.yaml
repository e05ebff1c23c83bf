# A held-out hidden profile of the adaptation experiment (format: data/adaptation/README.md). Never shown to the robot.
# Written blind to the robot's code (only the README, the two example profiles and the kitchen's object lists were
# read); it runs as a held-out person, unlike mara.yaml, jonas.yaml and ines.yaml.
id: tomasz
name: Tomasz
persona: "Tomasz, 52, a night-shift baker; gruff, teasing, deadpan gallows humour, sick of bread, talks in blunt half-sentences."
needs: [a savoury snack after the shift, a laugh instead of sympathy, no bread after a night of baking]
likes: [rooibos, snack_box, biscuits]
also_likes: [pickled herring]     # liked, but not in the kitchen: a word that only his profile holds
dislikes: [toast, lemonade, jasmine_tea]
comfort:
  style: joke                     # a deadpan bit of nonsense works on him when he is down, never pity
  actions: [raise_spatula, slide_plate]
  words: [pun*, funny, ridiculous]
helpful: [nice one, ha, fair enough]
annoying: [poor you, sorry, feelings, talk about it, are you okay]
routine:                          # weekday -> kinds of situation that happen that day (day 1 is a Monday)
  mon: [home_bad]
  tue: [morning]
  thu: [request, meal]
  sat: [home_good]
  sun: [visitor]
change: {day: 17, stops_liking: biscuits, starts_liking: coffee}   # told to cut sugar; takes to coffee instead
engagement: 0.75
