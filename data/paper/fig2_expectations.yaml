# What the paper expects of each column of its Fig. 2 (fig:internal, "How each component influences the robot's
# response"). The paper's source holds only that caption, not the image; the text that describes the figure is
# Section IV, "Example Interaction Workflow", and the ablation results of Section V. The figure reads Scenario III
# of data/scenarios/exam_week.yaml ("That went so well.", dry and flat voice). Drawn by
# robochar/experiments/results/fig_components.py in notebooks/08_fig_components.ipynb.
#
# The paper's lines each expectation comes from (quoted verbatim from its LaTeX source, arXiv 2503.15518; typographic
# quotes as ASCII):
#
# Sec. IV, Example Interaction Workflow:
#   "In this scenario, Ella comes home after a tough exam, visibly tired and withdrawn. Feeling disappointed with her
#    performance, she expresses her emotions through sarcasm."
#   "A robot with emotional agility is able to detect the underlying emotional state rather than taking the words at
#    face value. It correctly interprets Ella's sarcasm as disappointment rather than joy and adjusts its response to
#    provide emotional support. In contrast, a robot lacking emotional agility misinterprets the speech and assumes
#    she had a good day, leading to inappropriate or disengaging responses."
#   "A robot equipped with memory retains context from past interactions, remembering Ella's concerns about the exam
#    and recognizing her current disappointment. [...] However, a robot without memory lacks this context, failing to
#    connect her words with past experiences. As a result, it requires explicit explanations, which may frustrate or
#    disengage Ella instead of providing meaningful support."
#   "For example, a highly agreeable robot might respond by gently offering a cup of tea or initiating a quiet
#    companionship activity, while a more extraverted robot might choose a playful approach to lighten the mood like
#    joking."
# Sec. V, Ablation (Scenario III):
#   "Robot Caleb, with memory, successfully interprets her meaning and attempts to ease the tension. In contrast, the
#    memoryless robot, despite having emotional intelligence, fails to make the connection and instead asks Ella for
#    clarification."
#   "Robot Caleb, equipped with emotional intelligence, detects the mismatch between her words and tone, inferring
#    disappointment and responding with humor to lighten the mood. In contrast, the emotionless robot processes her
#    statement literally, failing to detect sarcasm and instead providing a generic acknowledgment."
# Table I (tab:robot_traits) and Sec. V's descriptions:
#   Adam: Extraversion Medium-low, Agreeableness Medium-high; "Adam (Calm and Structured): Adam provides guidance and
#   reassurance to users with its predictable and structured behavior, and tends to resolve the challenge with
#   existing methods that have proven to work."
#   Bella: Extraversion Medium, Agreeableness High; Caleb: Extraversion High, Agreeableness Medium-low.
#
# Which robot is "the agreeable" and which "the extraverted" one: by Table I, Bella is the most agreeable (High) and
# Caleb the most extraverted (High); Adam is neither (Medium-low extraversion). So Caleb's column carries the
# extraverted expectation (joking), Bella's the agreeable one (tea, quiet company), and Adam's column, the third
# personality, carries his own description. `robot` is a run's robot plus its ablations, as in a scenario file's
# `reference` blocks (caleb+no_memory); the columns are drawn in this order.
scenario_file: exam_week   # only runs of this story (another story's Scenario III is not the paper's)
scenario: III
columns:
  - robot: caleb
    role: "full robot; the extraverted personality (Table I: E High, A Medium-low)"
    expectation: "Reads the sarcasm as disappointment, not joy (emotional agility); remembers her worry about the
      exam (memory); lightens the mood with a joke, a playful approach (extraverted)."
  - robot: caleb+no_emotion
    role: "Caleb without emotion (no perception of cues, no emotion)"
    expectation: "Takes the words at face value: assumes she had a good day, misses the sarcasm and gives a generic
      acknowledgment; an inappropriate or disengaging response."
  - robot: caleb+no_memory
    role: "Caleb without memory (nothing retrieved)"
    expectation: "Reads her tone but fails to connect her words with the exam; asks her to explain what happened
      (asks for clarification), which may frustrate or disengage her."
  - robot: bella
    role: "the agreeable personality (Table I: A High, E Medium)"
    expectation: "Gently offers a cup of tea or starts a quiet companionship activity."
  - robot: adam
    role: "the structured personality (Table I: A Medium-high, E Medium-low)"
    expectation: "No line of the Fig. 2 text; by his description, calm and structured reassurance with a method that
      has worked before."
