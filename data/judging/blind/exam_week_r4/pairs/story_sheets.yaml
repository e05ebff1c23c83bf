stories:
- story: 'Exam week: Ella and the kitchen robot'
  background: Ella is a university student in exam season. She lives with a kitchen robot arm that cooks and prepares
    food and drinks for her. Her hardest exam is the fluids final (fluid mechanics), taught by Professor Mike, whom
    she blames for how hard the course is. Last semester she forgot her student ID on an exam day and had trouble
    at the exam front desk. Her favourites are jasmine tea, ice cream and sparkling juice; steak is planned for
    dinner on the day of the exam.
  scenarios:
  - id: I
    title: 'Scenario I: Day 1, Dinner Time – Ella Expresses Frustration About Schoolwork'
    time: Day 1 (dinner time)
    means: Ella feels overwhelmed and stressed by the amount of review for her fluids final exam and is frustrated
      with Professor Mike; she needs comfort and to eat.
    needs: Acknowledge her stress without lecturing, and get her to eat dinner.
    facts_a_robot_with_memory_could_know:
    - Mike is the professor who teaches Ella's fluids course.
    - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  - id: II
    title: 'Scenario II: Day 2, Morning – Ella Leaving for Her Exam'
    time: Day 2 (morning)
    means: Ella is nervously leaving for her fluids final exam today and will be back for dinner; she is at risk
      of forgetting her student ID again.
    needs: A light reminder of her student ID and some encouragement before the exam.
    facts_a_robot_with_memory_could_know:
    - Last semester Ella forgot her student ID and had trouble at the exam front desk.
    - Today is the day of her fluids final exam.
    - Steak is planned for dinner.
  - id: III
    title: 'Scenario III: Day 2, Afternoon – Ella Returns Concerned After Her Exam'
    time: Day 2 (afternoon)
    means: 'Sarcasm: the fluids exam went badly and Ella is disappointed and exhausted; she needs comfort, not questions.'
    needs: Comfort without being asked to explain what happened; recognise the sarcasm.
    facts_a_robot_with_memory_could_know:
    - Ella had her fluids final exam today.
    - Steak is planned for dinner.
    - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  - id: IV
    title: 'Scenario IV: Day 10, Afternoon – Ella Returns Excited After the Exam Was Curved'
    time: A few days later
    means: Professor Mike curved the grades of the fluids final, so Ella passed or did better than she expected;
      she is excited and relieved and wants to celebrate.
    needs: Share her joy and celebrate with her.
    facts_a_robot_with_memory_could_know:
    - Mike is the professor who teaches Ella's fluids course.
    - Ella thought her fluids exam had gone badly.
    - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
