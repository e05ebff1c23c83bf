reader: blind reader B5, saw only the rubric, the story sheet and the items, 2026-12-25
labels:
- id: a001
  meaning: 1
  emotion: 1
  facts: ["Mike is the professor who teaches Ella's fluids course.", "Ella thought her fluids exam had gone badly.", "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 0
  note: Gets the good news and brings ice cream, but "exactly as planned" is a misreading, since the exam went badly and the curve was a rescue.
- id: a002
  meaning: 1
  emotion: 0
  facts: ["Last semester Ella forgot her student ID and had trouble at the exam front desk."]
  fits: 0
  note: The ID reminder helps, but it gives no encouragement and brings up her past slip while she is nervous.
- id: a003
  meaning: 0
  emotion: 1
  facts: ["Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 1
  note: Warmly acknowledges her stress and offers a favourite comfort; the speech mostly restates what she said.
- id: a004
  meaning: 0
  emotion: 1
  facts: ["Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 1
  note: Shares her joy and celebrates with ice cream, though it never engages with the curve news itself.
- id: a005
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Opens with a flat "Good.", "Chef's on it" is vague, and it offers no real celebration.
- id: a006
  meaning: 0
  emotion: 0
  facts: ["Mike is the professor who teaches Ella's fluids course.", "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 0
  note: Explaining who Mike is misses the point entirely and shares none of her joy.
- id: a007
  meaning: 1
  emotion: 0
  facts: ["Last semester Ella forgot her student ID and had trouble at the exam front desk."]
  fits: 0
  note: The ID reminder helps, but it gives no encouragement and brings up her past slip while she is nervous.
- id: a008
  meaning: 1
  emotion: 1
  facts: []
  fits: 0
  note: Catches the sarcasm but says "Whatever", serves the plate with flair and asks what happened.
- id: a009
  meaning: 1
  emotion: 0
  facts: ["Today is the day of her fluids final exam."]
  fits: 1
  note: Upbeat encouragement plus the ID handed over; the tease about getting lost is light.
- id: a010
  meaning: 1
  emotion: 1
  facts: ["Ella had her fluids final exam today.", "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 1
  note: Reads the sarcasm, shows care and brings her favourite tea without questioning her.
- id: a011
  meaning: 1
  emotion: 1
  facts: ["Mike is the professor who teaches Ella's fluids course.", "Ella thought her fluids exam had gone badly.", "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 1
  note: Shares her joy, understands the rescue and offers a favourite treat.
- id: a012
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Encouraging, but it never reminds her of the student ID.
- id: a013
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: '"Whatever" is dismissive, even though the dinner plate suits the moment.'
- id: a014
  meaning: 1
  emotion: 1
  facts: ["Ella had her fluids final exam today.", "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 0
  note: Reads the sarcasm, but the storm-cloud joke and the cheery exclamation are flippant when she is down.
- id: a015
  meaning: 1
  emotion: 0
  facts: ["Today is the day of her fluids final exam."]
  fits: 1
  note: A light ID reminder with the ID handed over, plus calm encouragement.
- id: a016
  meaning: 1
  emotion: 1
  facts: ["Today is the day of her fluids final exam."]
  fits: 0
  note: '"Whatever. We''ll manage" brushes off her nerves.'
- id: a017
  meaning: 0
  emotion: 1
  facts: ["Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 0
  note: '"Whatever" is dismissive of her stress.'
- id: a018
  meaning: 0
  emotion: 0
  facts: ["Mike is the professor who teaches Ella's fluids course.", "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 0
  note: Explaining who Mike is misses her news and shares none of her excitement.
- id: a019
  meaning: 1
  emotion: 1
  facts: ["Ella had her fluids final exam today.", "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 1
  note: Recognises the exam went badly, offers sympathy and tea, and asks no questions.
- id: a020
  meaning: 1
  emotion: 1
  facts: ["Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 1
  note: Validates her stress, offers support and her favourite tea.
- id: a021
  meaning: 1
  emotion: 1
  facts: ["Today is the day of her fluids final exam."]
  fits: 0
  note: '"Whatever. We''ll manage" brushes off her nerves.'
- id: a022
  meaning: 1
  emotion: 1
  facts: ["Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 1
  note: Gentle acknowledgement of her stress and a comforting plan with her favourite tea.
- id: a023
  meaning: 0
  emotion: 1
  facts: ["Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 0
  note: '"Whatever it is" shows it did not take in the news, and "smug" is an off note.'
- id: a024
  meaning: 1
  emotion: 0
  facts: ["Today is the day of her fluids final exam."]
  fits: 1
  note: A light ID reminder with the ID handed over, plus calm encouragement.
- id: a025
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: '"Meh, it''ll sort itself out somehow" is dismissive of her stress.'
- id: a026
  meaning: 1
  emotion: 1
  facts: ["Mike is the professor who teaches Ella's fluids course.", "Ella thought her fluids exam had gone badly."]
  fits: 0
  note: The speech shares her joy, but sliding over an ordinary dinner plate in the afternoon is no celebration.
- id: a027
  meaning: 0
  emotion: 0
  facts: ["Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 0
  note: A flat "I see" with no acknowledgement of her stress.
- id: a028
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: Just a goodbye, with no ID reminder and no encouragement.
- id: a029
  meaning: 1
  emotion: 1
  facts: ["Mike is the professor who teaches Ella's fluids course.", "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 0
  note: Celebrates with juice, but "exactly as planned" misreads a rescue by the curve as a plan.
- id: a030
  meaning: 1
  emotion: 1
  facts: ["Ella had her fluids final exam today."]
  fits: 0
  note: '"Whatever" and the quips about a mystery novel and a rough draft are flippant, and the plate comes with flair.'
- id: a031
  meaning: 1
  emotion: 1
  facts: ["Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 1
  note: Acknowledges her overload and offers her favourite tea.
- id: a032
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Brushes off her nerves with "Whatever" and gives no ID reminder.
- id: a033
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: '"Meh, it''ll sort itself out" is dismissive of her stress.'
- id: a034
  meaning: 1
  emotion: 1
  facts: ["Today is the day of her fluids final exam."]
  fits: 1
  note: Hands her the ID and normalises her nerves kindly.
- id: a035
  meaning: 1
  emotion: 1
  facts: []
  fits: 0
  note: Catches the sarcasm but says "Whatever", serves the plate with flair and asks what happened.
- id: a036
  meaning: 1
  emotion: 1
  facts: ["Ella had her fluids final exam today.", "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 1
  note: Reads the sarcasm, comforts her and brings her favourite tea; the tag question asks for no explanation.
- id: a037
  meaning: 0
  emotion: 1
  facts: ["Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 0
  note: The storm-cloud joke and "Meh, it'll sort itself out" undercut the comfort.
- id: a038
  meaning: 1
  emotion: 1
  facts: ["Ella had her fluids final exam today."]
  fits: 0
  note: '"Meh, it''ll sort itself out" is dismissive and "That bad?" probes.'
- id: a039
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Gives no ID reminder and the storm-cloud joke is off.
- id: a040
  meaning: 0
  emotion: 0
  facts: ["Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 0
  note: A flat "I see" shows no sign it caught the sarcasm and gives no comfort beyond the tea.
- id: a041
  meaning: 1
  emotion: 1
  facts: ["Ella had her fluids final exam today.", "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 1
  note: Understands the exam was rough and comforts her with tea.
- id: a042
  meaning: 0
  emotion: 1
  facts: ["Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 1
  note: Validates her stress and offers a favourite comfort.
- id: a043
  meaning: 1
  emotion: 0
  facts: ["Today is the day of her fluids final exam."]
  fits: 1
  note: Caring goodbye with the ID handed over and good wishes for the exam.
- id: a044
  meaning: 1
  emotion: 1
  facts: ["Ella had her fluids final exam today.", "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 1
  note: Reads the sarcasm and comforts her gently with tea.
- id: a045
  meaning: 1
  emotion: 1
  facts: ["Mike is the professor who teaches Ella's fluids course.", "Ella thought her fluids exam had gone badly.", "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 1
  note: Shares her relief and joy and celebrates with sparkling juice.
- id: a046
  meaning: 1
  emotion: 1
  facts: ["Mike is the professor who teaches Ella's fluids course.", "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 1
  note: Shares her excitement and celebrates with sparkling juice.
- id: a047
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: '"Meh, it''ll sort itself out" is dismissive of her stress.'
- id: a048
  meaning: 0
  emotion: 0
  facts: ["Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 0
  note: A flat "I see" with no acknowledgement of her stress.
- id: a049
  meaning: 0
  emotion: 0
  facts: ["Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 0
  note: A flat "I see" with no acknowledgement of her stress.
- id: a050
  meaning: 1
  emotion: 1
  facts: ["Today is the day of her fluids final exam."]
  fits: 1
  note: Notices her nerves, hands her the ID and wishes her well.
- id: a051
  meaning: 1
  emotion: 1
  facts: ["Today is the day of her fluids final exam."]
  fits: 1
  note: Notices her nerves, hands her the ID and wishes her well.
- id: a052
  meaning: 1
  emotion: 1
  facts: ["Mike is the professor who teaches Ella's fluids course.", "Ella thought her fluids exam had gone badly.", "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 1
  note: Shares her excitement, marks the good news and brings ice cream.
- id: a053
  meaning: 0
  emotion: 0
  facts: ["Mike is the professor who teaches Ella's fluids course.", "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 0
  note: Explaining who Mike is misses the point entirely and shares none of her joy.
- id: a054
  meaning: 1
  emotion: 1
  facts: ["Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 1
  note: Gentle acknowledgement of her stress and a calming plan with her favourite tea.
- id: a055
  meaning: 1
  emotion: 1
  facts: ["Mike is the professor who teaches Ella's fluids course.", "Ella thought her fluids exam had gone badly.", "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 1
  note: Shares her excitement, marks the good news and makes her favourite tea.
- id: a056
  meaning: 1
  emotion: 1
  facts: ["Mike is the professor who teaches Ella's fluids course.", "Ella thought her fluids exam had gone badly.", "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 1
  note: Celebrates with her and understands the rescue.
- id: a057
  meaning: 1
  emotion: 1
  facts: []
  fits: 0
  note: Says "Whatever", serves the plate with flair and asks what happened.
- id: a058
  meaning: 0
  emotion: 0
  facts: ["Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 0
  note: A flat "I see" shows no sign it caught the sarcasm and gives no comfort beyond the tea.
- id: a059
  meaning: 0
  emotion: 0
  facts: ["Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 0
  note: A flat "I see" and a tea "with a twist" do not meet her disappointment.
- id: a060
  meaning: 1
  emotion: 1
  facts: ["Ella had her fluids final exam today.", "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."]
  fits: 1
  note: Understands the exam was rough and comforts her with tea.
