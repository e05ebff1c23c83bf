# Day logs for the reflection benchmark (benchmarks/reflection.py, tests/test_memory_reflection_eval.py).
#
# Written for issue 10 BEFORE the reflection code was changed or tuned, and not edited afterwards: twelve days of
# a kitchen robot living with Nora, each turn as the robot perceived it (her words, the cues it saw) and what it did
# and said, and for each day the facts a careful reader would take from that day alone. Facts are about what the
# turns show; nothing comes from a simulated person's hidden state (there is none here).
#
# Format:
#   person: who the robot lives with
#   days: list of
#     day: simulated day (1, 2, ...)
#     turns: list of {hour, speaker, utterance, cues?, action?, speech?, reaction?, reaction_cues?}
#       (speaker = who spoke; reaction = her words after the robot's action and speech)
#     facts: list of {relation, match, text}
#       relation: likes | dislikes | comforted_by | routine | family | friend | teacher | classmate | colleague |
#                 concern | event
#       match: words that any correct statement of the fact must contain (case-insensitive, word stems)
#       text: the fact in words
person: Nora
days:
  - day: 1
    turns:
      - hour: 7.0
        speaker: Nora
        utterance: "Morning! Coffee please, with oat milk. I can't stand regular milk in it."
        cues: "yawning, still in her running clothes"
        action: "brew_drink(drink=coffee)"
        speech: "Coffee with oat milk, coming up."
        reaction: "Perfect, thank you."
      - hour: 7.5
        speaker: Nora
        utterance: "I go for a run every morning before work, it clears my head."
        cues: "stretching by the counter"
        speech: "A morning run sounds like a good habit."
      - hour: 19.0
        speaker: Nora
        utterance: "My sister Lena is coming over on Saturday for dinner."
        cues: "smiling while looking at her phone"
        speech: "Shall I plan something special for Saturday?"
        reaction: "Yes, she loves lasagne."
    facts:
      - {relation: likes, match: [oat milk], text: "Nora takes her coffee with oat milk."}
      - {relation: dislikes, match: [milk], text: "Nora can't stand regular milk in her coffee."}
      - {relation: routine, match: [run, morning], text: "Nora goes for a run every morning before work."}
      - {relation: family, match: [Lena, sister], text: "Lena is Nora's sister."}
      - {relation: event, match: [Lena, Saturday], text: "Lena is coming for dinner on Saturday."}
  - day: 2
    turns:
      - hour: 7.2
        speaker: Nora
        utterance: "Coffee again, you remember how I take it?"
        cues: "tying her shoes"
        action: "brew_drink(drink=coffee)"
        speech: "With oat milk, of course."
        reaction: "You remembered!"
      - hour: 18.5
        speaker: Nora
        utterance: "I'm really worried about the budget presentation on Thursday. My boss Daniel will be there."
        cues: "frowning, rubbing her temples"
        action: "brew_drink(drink=chamomile_tea)"
        speech: "You have prepared well. Some chamomile tea?"
        reaction: "Thanks, the tea helps."
    facts:
      - {relation: concern, match: [presentation], text: "Nora is worried about the budget presentation on Thursday."}
      - {relation: colleague, match: [Daniel, boss], text: "Daniel is Nora's boss."}
      - {relation: comforted_by, match: [chamomile], text: "Chamomile tea helps Nora when she is worried."}
  - day: 3
    turns:
      - hour: 7.0
        speaker: Nora
        utterance: "No run today, my knee hurts."
        cues: "limping slightly"
        speech: "Rest is good. Shall I get the ice pack?"
        action: "fetch(item=ice_pack)"
        reaction: "Yes please, that's kind."
      - hour: 20.0
        speaker: Nora
        utterance: "I hate cilantro, please never put it in anything."
        cues: "picking leaves out of the salad"
        speech: "Noted: no cilantro."
    facts:
      - {relation: concern, match: [knee], text: "Nora's knee hurts; she skipped her run."}
      - {relation: dislikes, match: [cilantro], text: "Nora hates cilantro."}
  - day: 4
    turns:
      - hour: 17.5
        speaker: Nora
        utterance: "The presentation went great! Daniel said it was the best one this quarter."
        cues: "beaming, dropping her bag"
        action: "dance()"
        speech: "Congratulations! I knew you would do well."
        reaction: "Ha, you're funny. Thanks!"
      - hour: 19.0
        speaker: Nora
        utterance: "Let's celebrate with some dark chocolate, it's my favourite treat."
        cues: "opening the cupboard"
        action: "fetch(item=dark_chocolate)"
        speech: "Here you go."
    facts:
      - {relation: event, match: [presentation], text: "Nora's presentation went well; Daniel praised it."}
      - {relation: likes, match: [dark chocolate], text: "Dark chocolate is Nora's favourite treat."}
  - day: 5
    turns:
      - hour: 8.0
        speaker: Nora
        utterance: "On Fridays I work from home, so I'll be in the kitchen a lot."
        cues: "setting up her laptop at the table"
        speech: "I will keep the noise down."
      - hour: 12.5
        speaker: Nora
        utterance: "My friend Priya is coming by for lunch. She's vegetarian."
        cues: "checking the fridge"
        speech: "I can make a vegetable curry."
        reaction: "Great idea."
    facts:
      - {relation: routine, match: [Friday, home], text: "Nora works from home on Fridays."}
      - {relation: friend, match: [Priya, friend], text: "Priya is Nora's friend."}
      - {relation: event, match: [Priya, vegetarian], text: "Priya is vegetarian."}
  - day: 6
    turns:
      - hour: 18.0
        speaker: Lena
        utterance: "Hi, I'm Lena, Nora's sister. She told me about you."
        cues: "waving at the robot"
        speech: "Welcome, Lena. Nora said you love lasagne."
        reaction: "She's right, I do!"
      - hour: 19.0
        speaker: Nora
        utterance: "Lena and I used to cook with our grandmother every Sunday."
        cues: "laughing with Lena"
        speech: "That sounds lovely."
    facts:
      - {relation: likes, match: [Lena, lasagne], text: "Lena loves lasagne."}
      - {relation: family, match: [grandmother], text: "Nora and Lena used to cook with their grandmother on Sundays."}
  - day: 7
    turns:
      - hour: 9.0
        speaker: Nora
        utterance: "I usually do my grocery shopping on Sunday mornings."
        cues: "writing a list"
        speech: "Shall I check what we are missing?"
        reaction: "Yes, check the oat milk."
      - hour: 21.0
        speaker: Nora
        utterance: "I'm nervous about my mother's surgery next week."
        cues: "quiet, staring at her tea"
        action: "brew_drink(drink=chamomile_tea)"
        speech: "I'm here if you want to talk. Chamomile tea?"
        reaction: "Thank you. That helps a little."
    facts:
      - {relation: routine, match: [grocery, Sunday], text: "Nora does her grocery shopping on Sunday mornings."}
      - {relation: concern, match: [mother, surgery], text: "Nora is nervous about her mother's surgery next week."}
      - {relation: comforted_by, match: [chamomile], text: "Chamomile tea helps Nora when she is nervous."}
  - day: 8
    turns:
      - hour: 7.0
        speaker: Nora
        utterance: "My knee feels better, I'm back to running."
        cues: "in running clothes, energetic"
        speech: "Glad to hear it. Enjoy your run."
      - hour: 19.5
        speaker: Nora
        utterance: "Could you not play music while I'm on a call? It distracts me."
        cues: "holding her phone to her ear, annoyed"
        action: "stop()"
        speech: "Sorry, music off."
    facts:
      - {relation: routine, match: [run], text: "Nora is running in the mornings again."}
      - {relation: dislikes, match: [music, call], text: "Nora doesn't want music while she is on a call."}
  - day: 9
    turns:
      - hour: 18.0
        speaker: Nora
        utterance: "Mum's surgery went well. Dr. Okafor said she can go home on Monday."
        cues: "relieved, sitting down heavily"
        speech: "That's wonderful news."
        reaction: "I'm so relieved."
      - hour: 19.0
        speaker: Nora
        utterance: "I prefer green tea in the evening, coffee keeps me awake."
        cues: "pushing the coffee cup away"
        action: "brew_drink(drink=green_tea)"
        speech: "Green tea it is."
    facts:
      - {relation: event, match: [surgery], text: "Nora's mother's surgery went well."}
      - {relation: person, match: [Okafor], text: "Dr. Okafor is her mother's doctor."}
      - {relation: likes, match: [green tea, evening], text: "Nora prefers green tea in the evening."}
  - day: 10
    turns:
      - hour: 12.0
        speaker: Nora
        utterance: "Priya invited me to her birthday party on Friday. What should I bake?"
        cues: "browsing recipes"
        speech: "Priya is vegetarian; a carrot cake would work."
        reaction: "Good thinking, carrot cake it is."
      - hour: 20.0
        speaker: Nora
        utterance: "I'm stressed about the deadline for the annual report."
        cues: "typing fast, sighing"
        action: "fetch(item=dark_chocolate)"
        speech: "A piece of dark chocolate for the deadline?"
        reaction: "You know me too well."
    facts:
      - {relation: event, match: [Priya, birthday], text: "Priya's birthday party is on Friday."}
      - {relation: concern, match: [report, deadline], text: "Nora is stressed about the annual report deadline."}
      - {relation: comforted_by, match: [dark chocolate], text: "Dark chocolate cheers Nora up when she is stressed."}
  - day: 11
    turns:
      - hour: 7.0
        speaker: Nora
        utterance: "Every Wednesday I have yoga after work, so dinner should be late."
        cues: "packing a yoga mat"
        speech: "Dinner at eight on Wednesdays, then."
      - hour: 21.0
        speaker: Nora
        utterance: "My colleague Tom keeps taking credit for my work. It's so frustrating."
        cues: "slamming the laptop shut"
        speech: "That sounds unfair. Do you want to talk about it?"
        reaction: "Maybe later. Thanks for asking."
    facts:
      - {relation: routine, match: [yoga, Wednesday], text: "Nora has yoga after work every Wednesday."}
      - {relation: colleague, match: [Tom, colleague], text: "Tom is Nora's colleague."}
      - {relation: concern, match: [Tom, credit], text: "Nora is frustrated that Tom takes credit for her work."}
  - day: 12
    turns:
      - hour: 8.0
        speaker: Nora
        utterance: "I love the smell of fresh bread in the morning."
        cues: "smiling near the oven"
        speech: "I can bake a loaf on weekends."
        reaction: "That would be amazing."
      - hour: 18.0
        speaker: Nora
        utterance: "Lena's moving to Berlin next month, I'll miss her."
        cues: "sad, looking at a photo"
        action: "brew_drink(drink=green_tea)"
        speech: "You can call her every week. Some green tea?"
        reaction: "Yes, thank you."
    facts:
      - {relation: likes, match: [bread], text: "Nora loves the smell of fresh bread in the morning."}
      - {relation: event, match: [Lena, Berlin], text: "Lena is moving to Berlin next month."}
      - {relation: concern, match: [Lena, miss], text: "Nora will miss Lena."}
