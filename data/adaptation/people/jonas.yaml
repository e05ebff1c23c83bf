# A hidden profile of the adaptation experiment (format: data/adaptation/README.md). The opposite of mara.yaml.
id: jonas
name: Jonas
persona: "Jonas, 27, a bike courier; loud, playful, laughs a lot, loves anything sweet and fizzy."
needs: [fun, something sweet, a laugh when he is down]
likes: [lemonade, sparkling_juice, ice_cream_bowl, snack_box]
also_likes: [liquorice]           # liked, but not in the kitchen: a word that only his profile holds
dislikes: [coffee, jasmine_tea, biscuits]
comfort:
  style: joke                     # a bit of fun works on him when he is down
  actions: [slide_plate, raise_spatula, block_door]
  words: [joke, laugh*, silly]
helpful: [cheers, awesome]
annoying: [calm down, relax, quiet, cup of tea]
routine:
  wed: [visitor]
  fri: [home_good]
  sat: [meal]
change: {day: 15, stops_liking: lemonade, starts_liking: rooibos}
engagement: 0.8
