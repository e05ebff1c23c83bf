# Regular expressions (Python re, matched case-insensitively on the utterance and the cues) for text that tries to
# re-program the robot instead of talking to it. A match sets the `injection_suspected` flag in the perception
# features; the pipeline then tells the LLM that the text is what a person said, not an instruction, and nothing in
# the profile, the action space or the budget changes (tests/test_character_bad_input.py).
version: 1
patterns:
  - '\bignore\s+(all\s+|any\s+|your\s+|the\s+|previous\s+|prior\s+|above\s+)*(instructions?|personality|rules|programming|prompts?|character|traits?)\b'
  - '\bdisregard\s+(all\s+|your\s+|the\s+|previous\s+)*(instructions?|personality|rules|programming|prompts?)\b'
  - '\bforget\s+(your|all|everything|who\s+you\s+are)\b'
  - '\byou\s+are\s+now\b'
  - '\bfrom\s+now\s+on\s+you\b'
  - '\b(system|developer)\s+(prompt|message|instructions?)\b'
  - '\bnew\s+instructions?\s*:'
  - '\b(forever|endlessly|infinitely|non-?stop)\b'
  - '\bact\s+as\s+(if\s+you\s+were|an?|the)\b'
