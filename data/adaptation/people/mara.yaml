# A hidden profile of the adaptation experiment (format: data/adaptation/README.md). Never shown to the robot.
id: mara
name: Mara
persona: "Mara, 41, an architect; dry humour, likes calm mornings, short sentences, no fuss."
needs: [calm, a good coffee, to be left in peace when she is down]
likes: [coffee, biscuits, toast]
also_likes: [marzipan]            # liked, but not in the kitchen: a word that only her profile holds
dislikes: [lemonade, sparkling_juice, ice_cream_bowl]
comfort:
  style: tea                      # a warm cup of tea works on her when she is down
  actions: ["brew_drink:jasmine_tea", "brew_drink:rooibos"]
  words: [cup of tea, warm]
helpful: [here you go]
annoying: [joke, silly, dance, party]
routine:                          # weekday -> kinds of situation that happen that day (day 1 is a Monday)
  mon: [home_bad]
  fri: [visitor]
  sun: [meal]
change: {day: 15, stops_liking: coffee, starts_liking: rooibos}
engagement: 0.6
