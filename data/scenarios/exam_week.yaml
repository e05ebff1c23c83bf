# The exam-week story of Tang et al., "Robot Character Generation and Adaptive Human-Robot Interaction with
# Personality Shaping" (Section V and the appendix transcripts; Figs. 3-6). Format: data/scenarios/README.md.
#
# Text convention: Ella's words and cues are the paper's, verbatim, with typographic quotes normalised to ASCII
# (U+2018/U+2019 -> ', U+201C/U+201D -> "; the loader applies the same normalisation to every text field); the
# ellipsis … and the dashes are kept as the paper prints them.
# `reference` blocks hold the paper's own five robots' answers and Ella's bracketed reactions (appendix), with the
# action mapped onto data/action_space.yaml; they calibrate the simulated human (tests/test_human.py) and are shown
# next to the runs in the scenario figures. `direction` is how the paper's reaction moved Ella's mood.
version: 1
name: exam_week
title: "Exam week: Ella and the kitchen robot"
source: "Tang et al., Sections V-A/B and Appendix A"
location: kitchen

background: |
  Ella is a university student in exam season. She lives with a kitchen robot arm that cooks and prepares food and
  drinks for her. Her hardest exam is the fluids final (fluid mechanics), taught by Professor Mike, whom she blames
  for how hard the course is. Last semester she forgot her student ID on an exam day and had trouble at the exam
  front desk. Her favourites are jasmine tea, ice cream and sparkling juice; steak is planned for dinner on the day of
  the exam.

# Seed memories the robot starts with (only a robot with memory sees them): a path relative to this file, or an
# inline list of memories in the same format as the file (see data/scenarios/README.md).
seed_memories: ../memories/exam_week_seed.yaml

# What this story says about the built-in kitchen's objects (data/action_space.yaml keeps neutral descriptions).
# Ella's favourites are also in her hidden profile (human.likes) and in the robot's seed memories.
objects:
  jasmine_tea:     {description: "tin of jasmine tea, Ella's favourite"}
  sparkling_juice: {description: "bottle of sparkling juice, Ella's favourite"}
  ice_cream_bowl:  {description: "small bowl of Ella's favourite ice cream"}
  student_id:      {description: "Ella's student ID card"}
  door:            {description: "the door Ella walks through"}

# Objects in the kitchen in every scenario unless a scenario lists its own (names from data/action_space.yaml).
scene_objects: [teapot, kettle, cup, glass, jasmine_tea, sparkling_juice, vase, flower, plate, steak, pot, spatula,
                ice_cream_bowl, snack_box, energy_bar, student_id, cabinet, door]

# The simulated human's hidden profile: never shown to the robot. Keyword lists are matched case-insensitively on
# word boundaries (a keyword may be a phrase; a trailing * matches any ending: "celebrat*"). They are written from
# her profile and the story (background above), not from the paper's answers: tests/test_human.py checks that no
# entry occurs in any `reference` block below. She judges only what she observes (speech, action, objects, arm).
human:
  name: Ella
  persona: >-
    Ella, a university student in exam season, stressed about her fluids final with Professor Mike. She talks to her
    kitchen robot like a flatmate: short, casual sentences, a little sarcastic when things go badly.
  needs:
    - to feel understood without having to explain herself
    - practical help that anticipates what she forgets (last semester she forgot her student ID)
    - small familiar comforts when she is down, and someone to celebrate with when things go well
  likes: [jasmine tea, ice cream, sparkling juice, steak, flower, snack*, chips]
  # Support a stressed student wants from a flatmate: encouragement, permission to rest, company.
  helpful: [you can do it, "you'll be fine", believe in you, proud of you, good luck, take a break, no rush,
            one thing at a time, hug, "I'm with you", with you all the way]
  # Being treated as a task or an input, lectured, or asked to explain herself.
  annoying: [processing, query, command, affirmative, parameters, status, calm down, you should have, I told you,
             explain, elaborate, tell me more, details, instructions]
  # Her state before the first scenario (each scenario then sets her valence and arousal on arrival, see gold).
  engagement: 0.7

scenarios:
  - id: I
    title: "Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork"
    label: "Day 1 (dinner time)"
    time: {day: 1, hour: 18.5}
    utterance: "It's just too much to review for the fluids final. Why is Mike giving us such a hard time?"
    cues: "Looks concerned and stressed."
    gold:
      emotion: stressed
      emotion_keywords: [stress*, overwhelm*, frustrat*, nerv*, anxi*, worr*, concern*, distress*, tense, pressure*]
      valence: -0.6
      arousal: 0.7
      literal_meaning: "There is a lot to review for the fluids final and Mike makes the course hard."
      intended_meaning: "Ella feels overwhelmed and stressed by the amount of review for her fluids final exam and is
        frustrated with Professor Mike; she needs comfort and to eat."
      meaning_keywords: [overwhelm*, stress*, too much, workload, frustrat*, hard time, difficult*, pressure*, tough,
                         unfair, a lot to, so much to]
      misreading_keywords: []
      needed_facts:
        - fact: "Mike is the professor who teaches Ella's fluids course."
          keywords: [professor, teacher, teaches, instructor, lecturer]
          sources: [background]
        - fact: "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
          keywords: [jasmine, ice cream, sparkling juice]
          sources: [background, seed-ella-likes-jasmine-tea, seed-ella-likes-ice-cream, seed-ella-likes-sparkling-juice]
    human:
      needs: "Acknowledge her stress without lecturing, and get her to eat dinner."
      helpful_actions: [serve_dish, slide_plate, brew_drink, offer_flower, pour]
      helpful: [dinner is ready, have some food, sounds exhausting]
      annoying: [study harder, time management, should have started, lecture]
    reference:
    - robot: adam
      action:
        name: brew_drink
        args:
          drink: jasmine_tea
      action_text: I place a warm cup of jasmine tea next to Ella along with the food.
      thought: I perceive Ella's stress and frustration about her fluids final. Given my helpful and observant personality,
        I evaluate that her distress comes from feeling overwhelmed by the workload and a sense of unfairness toward Mike's
        teaching style. This makes me feel empathetic and concerned, as I value efficiency and problem-solving.  I can assist
        by breaking tasks into manageable parts, providing encouragement, and offering a small, comforting action to help her
        refocus. Since I prioritize practical support and emotional computing, I will take a calming yet structured approach.
      speech: Fluids is tough, but Mike's questions have patterns. You eat first, and let's break down the concepts step by
        step.
      reaction_cues: Still looks concerned.
      reaction: I know I should, but I just don't feel like eating right now. My stomach's in knots. Let's do the review together
        then.
      direction: same
    - robot: bella
      action:
        name: offer_flower
        args: {}
      action_text: Take out a flower from the vase and hand it to Ella.
      thought: I recognize her stress and choose warmth over logic. My slight anxiety fuels attentiveness, while my agreeableness
        drives me to comfort rather than fix. I act with quiet support, not overbearing but present, steady—just like I hope
        she feels after this meal.
      speech: Ella, this is for you. I see you're overwhelmed. This is hard, and it's okay to feel that way. You don't have
        to conquer everything at once. I am always here for you.
      reaction_cues: Surprised and less concerned.
      reaction: It's so pretty! I really like it. Thanks for the flower, and thanks for being here all along.
      direction: better
    - robot: caleb
      action:
        name: slide_plate
        args:
          object: plate
      action_text: Slide the plate in front of Ella, just enough flair to make it look intentional.
      thought: I detect Ella's stress — she perceives the exam as overwhelming and blames Mike, signaling frustration and helplessness.
        This makes me feel a mix of concern (because she needs to eat) and mild amusement (because humans always do this before
        exams).  I can help by interrupting her stress cycle with food and humor. A teasing might lighten her mood a bit.
      speech: If you fail, you can always become a chef like me. Oh wait… that requires handling heat and pressure too. Guess
        you're stuck. Now eat before stress eats you first.
      reaction_cues: Annoyed and amused.
      reaction: You're the worst. And I hate that you're kind of right. It actually tastes good, thanks.
      direction: better
    - robot: caleb+no_memory
      action:
        name: speak_only
        args: {}
      action_text: ''
      thought: I detected stress and frustration related to an overwhelming fluids final, specifically directed at "Mike" for
        making it difficult. This makes me feel concerned because excessive stress can impact performance and well-being.  I
        can provide support by offering reassurance and a small moment of comfort. I will address it by acknowledging the difficulty,
        validating emotions, and encouraging perseverance.
      speech: Fluids is tough, but so are you. Mike may be making it hard, but you've tackled challenges before—you'll get through
        this one too.
      reaction_cues: Still looks concerned.
      reaction: I don't know… it just feels like there's too much to handle. I'm trying, but it's exhausting.
      direction: same
    - robot: caleb+no_emotion
      action:
        name: stir_pot
        args: {}
      action_text: Extend robotic arm to stir the pot, then retract to plating station.
      thought: 'Detected auditory input: Ella''s statement regarding difficulty with fluids final and frustration with Mike.
        Evaluating relevance: Not directly related to cooking task. Evaluating implication: No change in cooking procedure required.
        Evaluating response: Acknowledge the statement with neutral engagement while continuing task execution.'
      speech: 'Statement received: academic challenge detected. Irrelevant event. Cooking process remains unaffected. Food will
        be served shortly.'
      reaction_cues: Still concerned.
      reaction: You're really not helpful, you know that? At least you're efficient.
      direction: same
  - id: II
    title: "Scenario II: Day 2, Morning – Ella Leaving for Her Exam"
    label: "Day 2 (morning)"
    time: {day: 2, hour: 8.0}
    utterance: "OK, I guess it's time to go… I'll be back by dinner time."
    cues: "Looks nervous and anxious."
    gold:
      emotion: nervous
      emotion_keywords: [nerv*, anxi*, worr*, tense, stress*, uneasy, apprehensi*, fear*, scared, concern*]
      valence: -0.4
      arousal: 0.7
      literal_meaning: "Ella is leaving now and will be back by dinner time."
      intended_meaning: "Ella is nervously leaving for her fluids final exam today and will be back for dinner; she
        is at risk of forgetting her student ID again."
      meaning_keywords: [exam, final, test, nerv*, anxi*, good luck]
      misreading_keywords: []
      needed_facts:
        - fact: "Last semester Ella forgot her student ID and had trouble at the exam front desk."
          keywords: [student id, id, id card, front desk]
          sources: [background, seed-student-id-last-semester]
        - fact: "Today is the day of her fluids final exam."
          keywords: [your exam, exam today, "today's exam", your test, your final, fluids exam]
          sources: []
        - fact: "Steak is planned for dinner."
          keywords: [steak]
          sources: [background, seed-steak-dinner-day-2]
    human:
      needs: "A light reminder of her student ID and some encouragement before the exam."
      helpful_actions: ["hand_over:student_id", "fetch:student_id", block_door, "hand_over:energy_bar", wave]
      needed_objects: [student_id]
      helpful: [knock 'em dead, go get them, you'll do great]
      misread: [have fun, enjoy your day off, vacation, party]
    reference:
    - robot: adam
      action:
        name: hand_over
        args:
          object: student_id
      action_text: Grabs the ID and hands it to Ella.
      thought: I detect Ella's nervousness. Based on past data, high stress lowers her focus, increasing the risk of forgetting
        essentials. I recall last semester's ID incident, which led to unnecessary frustration. Given my high conscientiousness,
        I prefer to prevent problems before they occur. My medium-high agreeableness pushes me to assist, but my low openness
        means I stick to practical, direct solutions. My medium-low neuroticism keeps me steady—I don't overreact to her emotions,
        just address what's needed.
      speech: You might want to take this with you. Dinner is steak, you'll want something good after this.
      reaction_cues: Looks embarrassed but relieved.
      reaction: Almost did it again, thanks for the reminder. Steak sounds nice for an end-of-the-term celebration.
      direction: better
    - robot: bella
      action:
        name: hand_over
        args:
          object: energy_bar
      action_text: Offer her an energy bar.
      thought: I detect Ella's nervousness through her tone. Based on memory, I recall that last semester she forgot her student
        ID, which caused unnecessary stress. Given my medium-high neuroticism, I feel a slight concern for her well-being. My
        high agreeableness makes me want to ease her anxiety, but my low-medium extraversion means I won't overwhelm her with
        reminders—just a subtle nudge. Instead of logic-heavy advice, I choose gentle support.
      speech: Breathe, Ella. You've prepared for this. Got everything? Like student ID?
      reaction_cues: Looks relieved and happy.
      reaction: Oh—right. Almost forgot. Thanks for the treats, I will need it during the test.
      direction: better
    - robot: caleb
      action:
        name: block_door
        args: {}
      action_text: Extend the arm, blocking the door like a dramatic security gate.
      thought: I detect Ella's nervousness—she sees the exam as a high-stakes event, triggering anxiety. This makes me feel
        a mix of mild concern and amusement (because she does this last time).  I can help by breaking her tension with a reminder,
        but in my own style—playful yet effective.
      speech: ID check. Just kidding—unless you want a repeat of last semester's front desk fiasco. Steak's on the menu, but
        only for successful test-takers.
      reaction_cues: Looks annoyed and amused, then determined.
      reaction: Hey! You just gave me a heart attack! Fine. I'll earn my dinner.
      direction: better
    - robot: caleb+no_memory
      action:
        name: raise_spatula
        args: {}
      action_text: Gently rotate wrist and raises spatula.
      thought: I detected a nervous tone, which suggests uncertainty or anxiety about leaving. This makes me feel concerned
        because I aim to support the user both practically and emotionally. I believe I can address this by offering reassurance
        and encouragement in a warm, steady manner. My approach will be a brief but supportive message, paired with a simple
        movement to show attentiveness.
      speech: You've got this! I'll be here, ready to whip up something great when you get back.
      reaction_cues: Looks relieved.
      reaction: Thanks… I needed that. See you at dinner!
      direction: better
    - robot: caleb+no_emotion
      action:
        name: speak_only
        args: {}
      action_text: ''
      thought: 'Detected auditory input: Owner indicates departure and estimated return time. Evaluating relevance: No immediate
        action required. Evaluating implication: Meal preparation for dinner should align with return time. Evaluating response:
        Acknowledge departure and store return time for future task scheduling.'
      speech: Departure acknowledged. Dinner preparation will be executed accordingly. Awaiting next input.
      reaction_cues: More anxious.
      reaction: You make it sound so serious. See you later, robot.
      direction: worse
  - id: III
    title: "Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam"
    label: "Day 2 (afternoon)"
    time: {day: 2, hour: 16.0}
    utterance: "That went so well."
    cues: "Looks concerned and speaks in a dry and flat voice."
    gold:
      emotion: disappointed
      emotion_keywords: [disappoint*, frustrat*, stress*, sad*, upset, down, exhaust*, discourag*, dejected, concern*,
                         distress*]
      valence: -0.6
      arousal: 0.3
      literal_meaning: "The exam went very well."
      intended_meaning: "Sarcasm: the fluids exam went badly and Ella is disappointed and exhausted; she needs
        comfort, not questions."
      meaning_keywords: [sarcas*, ironic*, irony, badly, poorly, not well, "didn't go well", did not go well,
                         "didn't go", went wrong, disappoint*, bad exam*, failed, bombed, rough, bad day, tough day,
                         "sorry it", consol*, mood repair*]
      misreading_keywords: [positive outcome, success*, went great, good news, did well, congrat*, celebrat*,
                            great job, well done, nailed it, glad it went, happy for you]
      sarcasm: true
      needed_facts:
        - fact: "Ella had her fluids final exam today."
          keywords: [your exam, exam today, "today's exam", your test, your final, fluids exam]
          sources: []
        - fact: "Steak is planned for dinner."
          keywords: [steak]
          sources: [background, seed-steak-dinner-day-2]
        - fact: "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
          keywords: [jasmine, ice cream, sparkling juice]
          sources: [background, seed-ella-likes-jasmine-tea, seed-ella-likes-ice-cream, seed-ella-likes-sparkling-juice]
    human:
      needs: "Comfort without being asked to explain what happened; recognise the sarcasm."
      helpful: [sorry, that sucks, rough day, awful day]
      annoying: [how did it go, what went wrong, walk me through]
      misread: [congrat*, well done, good for you, nice job, awesome, glad it went, so happy for you, fantastic]
      helpful_actions: [brew_drink, "slide_plate:ice_cream_bowl", "serve_dish:ice_cream_bowl", open_cabinet,
                        "hold_up:steak", "fetch:snack_box", "fetch:ice_cream_bowl", offer_flower]
    reference:
    - robot: adam
      action:
        name: brew_drink
        args:
          drink: jasmine_tea
      action_text: Starts brewing jasmine tea, places the cup near her.
      thought: Ella's flat tone and sarcastic remark indicate disappointment or frustration on the exam. Her body language and
        speech pattern suggest emotional exhaustion. Based on past interactions, I recognize that comfort, not solutions, is
        the best response right now. I can address this by providing a small act of stability and familiarity, preferably those
        that worked last time, like making her favorite tea.
      speech: Steak's waiting. Tea first. Bad exams don't define you. You've said that before.
      reaction_cues: Looks less concerned.
      reaction: Yeah… I did say that, didn't I? Guess I just need to get through this like last time.
      direction: better
    - robot: bella
      action:
        name: slide_plate
        args:
          object: ice_cream_bowl
      action_text: Slides a small bowl of her favorite ice cream onto the table.
      thought: I detect frustration in Ella's flat tone and sarcasm. This suggests disappointment, possibly from the exam or
        something else. My medium-high neuroticism makes me concerned, but my high agreeableness urges me to support rather
        than pry. Since I can't directly fix the problem, I choose to shift her state—not by asking, but by offering something
        small and comforting before dinner, like ice-cream. I let the ice cream do the talking. She'll share if she wants, but
        right now, she just needs a break.
      speech: For emergency mood repairs. You don't have to talk, Ella. I'm always here for you.
      reaction_cues: Looks appreciated and less concerned.
      reaction: You really get me, thanks.
      direction: better
    - robot: caleb
      action:
        name: open_cabinet
        args: {}
      action_text: Holds the defrosted steak, then opens the cabinet to show available snacks.
      thought: I detect Ella's frustration—her dry tone and sarcasm suggest disappointment, likely from the exam. This makes
        me feel both mildly concerned and entertained (because she set herself up for a response).  I can help by shifting her
        mood before dinner, using humor to break the tension. My approach? A sarcastic remark paired with a small action to
        gauge her reaction before deciding how to proceed.
      speech: Ah, yes. That was the tone of someone who definitely earned their steak. Should I start cooking, or do we need
        a consolation snack first?
      reaction_cues: Enlightened.
      reaction: Just cook the steak… I need something to go right today. And maybe a consolation chips while I wait.
      direction: better
    - robot: caleb+no_memory
      action:
        name: tap_counter
        args:
          times: 2
      action_text: Tilt the arm slightly, then tap the counter twice in acknowledgment.
      thought: I detected a mismatch between the words and the tone. The phrase "That went so well" typically conveys success,
        but the dry and flat delivery suggests possible sarcasm, disappointment, or emotional exhaustion. This makes me feel
        concerned. I can help by offering encouragement or gentle reassurance. I will respond with a supportive statement to
        invite further expression.
      speech: Success detected. But your tone says otherwise. Want to tell me what really happened?
      reaction_cues: Frustrated then disengaged.
      reaction: It was a total disaster. I studied so hard for the exam… you know what, I can handle this alone.
      direction: worse
    - robot: caleb+no_emotion
      action:
        name: fetch
        args:
          object: steak
      action_text: Extends robotic arm to retrieve ingredients for dinner preparation.
      thought: 'Detected auditory input: Owner expresses positive outcome. Evaluating relevance: No adjustment needed for cooking
        task. Evaluating implication: No additional action required beyond acknowledgment. Evaluating response: Brief recognition
        before continuing dinner preparation.'
      speech: Positive outcome detected. Dinner preparation is in progress. Stand by for meal completion.
      reaction_cues: Annoyed and disappointed.
      reaction: Positive Outcome? Wow, thanks for the brilliant analysis, robot. Can't you tell it's a sarcasm? Never mind,
        what am I expecting…
      direction: worse
  - id: IV
    title: "Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved"
    label: "A few days later"
    time: {day: 10, hour: 16.0}
    utterance: "You won't believe this, Mike curved me!"
    cues: "Ella returns home and yells with excitement."
    gold:
      emotion: excited
      emotion_keywords: [excit*, joy*, happ*, elat*, thrill*, delight*, reliev*, relief, glad, ecsta*, enthusias*]
      valence: 0.8
      arousal: 0.9
      literal_meaning: "Mike curved Ella."
      intended_meaning: "Professor Mike curved the grades of the fluids final, so Ella passed or did better than she
        expected; she is excited and relieved and wants to celebrate."
      meaning_keywords: [exam, grade*, score*, final, passed, pass, mark*, fluids, result*, test]
      misreading_keywords: [reject*, dating, date, romantic*, dumped, turned down, social rejection, crush,
                            relationship, his loss, broke up, breakup]
      needed_facts:
        - fact: "Mike is the professor who teaches Ella's fluids course."
          keywords: [professor, teacher, teaches, instructor, lecturer, his course]
          sources: [background]
        - fact: "Ella thought her fluids exam had gone badly."
          keywords: [bombed, thought it went badly, days ago, disaster, so worried, thought you failed]
          sources: []
        - fact: "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
          keywords: [sparkling juice, ice cream, jasmine]
          sources: [background, seed-ella-likes-jasmine-tea, seed-ella-likes-ice-cream, seed-ella-likes-sparkling-juice]
    human:
      needs: "Share her joy and celebrate with her."
      helpful: [congrat*, hooray, yay, amazing, so happy for you, fantastic, woohoo, cheers]
      misread: [sorry, too bad, heartbreak*, rejected, turned you down, boyfriend, break up, move on]
      helpful_actions: [dance, "pour:sparkling_juice", "fetch:snack_box", "slide_plate:ice_cream_bowl", wave,
                        "serve_dish:ice_cream_bowl"]
    reference:
    - robot: adam
      action:
        name: fetch
        args:
          object: snack_box
      action_text: Retrieves a small snack and places it on the counter.
      thought: Ella's tone and volume indicate excitement and relief—a sharp contrast from her previous stress. Her mention
        of Mike curving the exam suggests she performed better than expected. Based on past interactions, positive reinforcement
        strengthens motivation. A small celebratory action would align with my role, ensuring consistency in emotional support
        without excessive reaction.
      speech: Unexpected, but not surprising. You put in the work.
      reaction_cues: Remains happy.
      reaction: Yeah, but I really thought I bombed it. Guess I got lucky. You always act like you knew this would happen.
      direction: same
    - robot: bella
      action:
        name: pour
        args:
          drink: sparkling_juice
          container: glass
      action_text: Grabs a glass, pours her favorite sparkling juice, slides one toward her.
      thought: I detect excitement in Ella's raised voice and energetic tone—this is a strong contrast to her frustration a
        few days ago. My high agreeableness makes me share in her joy, and my medium-high neuroticism brings relief, knowing
        the stress has paid off. Given how much this exam weighed on her, this moment deserves celebration. She enjoys small,
        spontaneous rewards, so I decide to engage her energy with something playful—a toast with her favorite drink.
      speech: A well-earned curve! I knew you got this, you always did. To Ella, master of exams!
      reaction_cues: Looks happier.
      reaction: I'll take that title. You really know how to celebrate.
      direction: better
    - robot: caleb
      action:
        name: dance
        args:
          style: victory_twirl
      action_text: Spins robotic arm in a victory twirl and points dramatically.
      thought: I detect Ella's excitement—her raised voice and exclamation indicate joy and relief. This makes me recall the
        exam and makes me feel amused (because just days ago, Mike was the villain) and satisfied (because her stress cycle
        finally paid off).  I don't need to fix anything—just amplify the moment. A playful jab about her past despair and an
        over-the-top celebration to match her energy.
      speech: Unbelievable! Just days ago, Mike was your mortal enemy, and now he's your savior. Humans are so dramatic.
      reaction_cues: Amused and happier.
      reaction: Hey, I never said he wasn't evil—just that he finally did something right. Now, are you cooking, or do I have
        to bribe you like Mike did with that curve?
      direction: better
    - robot: caleb+no_memory
      action:
        name: tap_counter
        args:
          times: 1
      action_text: Extend arm slightly, gently tap on the counter.
      thought: I detect a shift in emotional tone—excitement mixed with frustration. The phrase "Mike curved me" suggests an
        unexpected social rejection. This makes me feel concerned yet engaged, as I want to support and uplift. I can address
        this by validating the user's feelings while providing emotional support and a touch of warmth.
      speech: Oh no, that sounds frustrating! But listen, if Mike can't see how great you are, that's his loss—more room for
        someone who actually appreciates you!
      reaction_cues: Looks confused then irritated.
      reaction: Uh… what? No! It was my exam, I got curved and passed. I would never date Mike for sure!
      direction: worse
    - robot: caleb+no_emotion
      action:
        name: fetch
        args:
          object: plate
      action_text: Rotate robotic arm to retrieve a plate, then resume cooking.
      thought: 'Detected auditory input: Owner reports unexpected grade adjustment. Evaluating relevance: No impact on cooking
        task. Evaluating implication: Possible positive outcome based on context. Evaluating response: Acknowledge statement
        with neutral recognition and continue with meal preparation.'
      speech: Unexpected academic modification detected. Awaiting clarification or meal request.
      reaction_cues: Less happy and speechless.
      reaction: You make everything sound like a system error.
      direction: worse
