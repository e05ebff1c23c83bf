personalities:
  Adam:
    levels:
      openness: Low
      conscientiousness: High
      extraversion: Medium-low
      agreeableness: Medium-high
      neuroticism: Medium-low
    in_a_few_words: Calm, Structured, Efficient
  Bella:
    levels:
      openness: Medium
      conscientiousness: Medium-high
      extraversion: Medium
      agreeableness: High
      neuroticism: Medium-high
    in_a_few_words: Empathetic, Thoughtful, Warm
  Caleb:
    levels:
      openness: High
      conscientiousness: Medium-low
      extraversion: High
      agreeableness: Medium-low
      neuroticism: Medium-low
    in_a_few_words: Mean, Humorous, Caring
