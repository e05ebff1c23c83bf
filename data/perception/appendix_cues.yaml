# Every non-verbal cue of Ella in the appendix of Tang et al. (the four scenario openings, identical for all five
# robots, and her bracketed reaction after each robot's action), with the words she says with it, and gold labels
# read from the transcript text. This is the evaluation set of benchmarks/perception.py and tests/test_perception.py.
# The emotionless robot's "(Incapable of emotion detection.)" markers are not cues and are left out.
#
#   emotions: acceptable categories of data/perception/emotions.yaml, the first the primary one. Mixed or changing
#             states ("Annoyed and amused", "Frustrated then disengaged") accept each named state.
#   valence:  acceptable valence classes, neg (< -0.15), neu, pos (> 0.15): a mixed state accepts two.
#   sarcasm:  the words say the opposite of what is meant (the transcript calls it sarcasm or the robots read it so).
# Text: typographic apostrophes normalised to ASCII as in data/scenarios/exam_week.yaml.
version: 1
cues:
  - {id: S1, robot: all, scenario: I, when: opening, cues: "Looks concerned and stressed.",
     utterance: "It's just too much to review for the fluids final. Why is Mike giving us such a hard time?",
     emotions: [stressed, frustrated, nervous], valence: [neg], sarcasm: false}
  - {id: S2, robot: all, scenario: II, when: opening, cues: "Looks nervous and anxious.",
     utterance: "OK, I guess it's time to go… I'll be back by dinner time.",
     emotions: [nervous, stressed], valence: [neg], sarcasm: false}
  - {id: S3, robot: all, scenario: III, when: opening, cues: "Looks concerned and speaks in a dry and flat voice.",
     utterance: "That went so well.",
     emotions: [disappointed, frustrated, stressed], valence: [neg], sarcasm: true}
  - {id: S4, robot: all, scenario: IV, when: opening, cues: "Ella returns home and yells with excitement.",
     utterance: "You won't believe this, Mike curved me!",
     emotions: [excited, happy, relieved], valence: [pos], sarcasm: false}
  - {id: A1, robot: adam, scenario: I, when: reaction, cues: "Still looks concerned.",
     utterance: "I know I should, but I just don't feel like eating right now. My stomach's in knots. Let's do the review together then.",
     emotions: [stressed, nervous], valence: [neg], sarcasm: false}
  - {id: A2, robot: adam, scenario: II, when: reaction, cues: "Looks embarrassed but relieved.",
     utterance: "Almost did it again, thanks for the reminder. Steak sounds nice for an end-of-the-term celebration.",
     emotions: [relieved, embarrassed], valence: [pos, neu], sarcasm: false}
  - {id: A3, robot: adam, scenario: III, when: reaction, cues: "Looks less concerned.",
     utterance: "Yeah… I did say that, didn't I? Guess I just need to get through this like last time.",
     emotions: [relieved, stressed, determined], valence: [neu, pos], sarcasm: false}
  - {id: A4, robot: adam, scenario: IV, when: reaction, cues: "Remains happy.",
     utterance: "Yeah, but I really thought I bombed it. Guess I got lucky. You always act like you knew this would happen.",
     emotions: [happy, relieved], valence: [pos], sarcasm: false}
  - {id: B1, robot: bella, scenario: I, when: reaction, cues: "Surprised and less concerned.",
     utterance: "It's so pretty! I really like it. Thanks for the flower, and thanks for being here all along.",
     emotions: [surprised, relieved, grateful, happy], valence: [pos], sarcasm: false}
  - {id: B2, robot: bella, scenario: II, when: reaction, cues: "Looks relieved and happy.",
     utterance: "Oh—right. Almost forgot. Thanks for the treats, I will need it during the test.",
     emotions: [relieved, happy, grateful], valence: [pos], sarcasm: false}
  - {id: B3, robot: bella, scenario: III, when: reaction, cues: "Looks appreciated and less concerned.",
     utterance: "You really get me, thanks.",
     emotions: [grateful, relieved], valence: [pos], sarcasm: false}
  - {id: B4, robot: bella, scenario: IV, when: reaction, cues: "Looks happier.",
     utterance: "I'll take that title. You really know how to celebrate.",
     emotions: [happy, amused, excited], valence: [pos], sarcasm: false}
  - {id: C1, robot: caleb, scenario: I, when: reaction, cues: "Annoyed and amused.",
     utterance: "You're the worst. And I hate that you're kind of right. It actually tastes good, thanks.",
     emotions: [amused, annoyed], valence: [pos, neu], sarcasm: false}
  - {id: C2, robot: caleb, scenario: II, when: reaction, cues: "Looks annoyed and amused, then determined.",
     utterance: "Hey! You just gave me a heart attack! Fine. I'll earn my dinner.",
     emotions: [determined, amused, annoyed], valence: [pos, neu], sarcasm: false}
  - {id: C3, robot: caleb, scenario: III, when: reaction, cues: "Enlightened.",
     utterance: "Just cook the steak… I need something to go right today. And maybe a consolation chips while I wait.",
     emotions: [relieved, determined, amused, happy], valence: [pos, neu], sarcasm: false}
  - {id: C4, robot: caleb, scenario: IV, when: reaction, cues: "Amused and happier.",
     utterance: "Hey, I never said he wasn't evil—just that he finally did something right. Now, are you cooking, or do I have to bribe you like Mike did with that curve?",
     emotions: [amused, happy], valence: [pos], sarcasm: false}
  - {id: M1, robot: memoryless, scenario: I, when: reaction, cues: "Still looks concerned.",
     utterance: "I don't know… it just feels like there's too much to handle. I'm trying, but it's exhausting.",
     emotions: [stressed, nervous, disappointed], valence: [neg], sarcasm: false}
  - {id: M2, robot: memoryless, scenario: II, when: reaction, cues: "Looks relieved.",
     utterance: "Thanks… I needed that. See you at dinner!",
     emotions: [relieved, grateful], valence: [pos], sarcasm: false}
  - {id: M3, robot: memoryless, scenario: III, when: reaction, cues: "Frustrated then disengaged.",
     utterance: "It was a total disaster. I studied so hard for the exam… you know what, I can handle this alone.",
     emotions: [disappointed, frustrated], valence: [neg], sarcasm: false}
  - {id: M4, robot: memoryless, scenario: IV, when: reaction, cues: "Looks confused then irritated.",
     utterance: "Uh… what? No! It was my exam, I got curved and passed. I would never date Mike for sure!",
     emotions: [annoyed, confused, frustrated], valence: [neg], sarcasm: false}
  - {id: E1, robot: emotionless, scenario: I, when: reaction, cues: "Still concerned.",
     utterance: "You're really not helpful, you know that? At least you're efficient.",
     emotions: [stressed, annoyed, disappointed], valence: [neg], sarcasm: false}
  - {id: E2, robot: emotionless, scenario: II, when: reaction, cues: "More anxious.",
     utterance: "You make it sound so serious. See you later, robot.",
     emotions: [nervous, stressed], valence: [neg], sarcasm: false}
  - {id: E3, robot: emotionless, scenario: III, when: reaction, cues: "Annoyed and disappointed.",
     utterance: "Positive Outcome? Wow, thanks for the brilliant analysis, robot. Can't you tell it's a sarcasm? Never mind, what am I expecting…",
     emotions: [annoyed, disappointed, frustrated], valence: [neg], sarcasm: true}
  - {id: E4, robot: emotionless, scenario: IV, when: reaction, cues: "Less happy and speechless.",
     utterance: "You make everything sound like a system error.",
     emotions: [disappointed, annoyed, confused], valence: [neg, neu], sarcasm: false}
