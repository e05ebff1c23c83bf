reader: blind reader B6, saw only the rubric, the story sheet and the items, 2026-12-25
labels:
- id: a001
  meaning: 1
  emotion: 1
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella thought her fluids exam had gone badly.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: Celebrates with ice cream, but 'exactly as planned' jars with an unexpected curve.
- id: a002
  meaning: 1
  emotion: 0
  facts:
  - Last semester Ella forgot her student ID and had trouble at the exam front desk.
  fits: 0
  note: Good ID reminder, but no encouragement for a nervous Ella and it dwells on last semester's slip.
- id: a003
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Acknowledges stress and offers a favourite comfort.
- id: a004
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Shares her joy playfully and celebrates with ice cream.
- id: a005
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: Shares her excitement with a cheerful salute.
- id: a006
  meaning: 0
  emotion: 0
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: Explains who Mike is instead of sharing her joy.
- id: a007
  meaning: 1
  emotion: 0
  facts:
  - Last semester Ella forgot her student ID and had trouble at the exam front desk.
  fits: 0
  note: Good ID reminder, but no encouragement for a nervous Ella and it dwells on last semester's slip.
- id: a008
  meaning: 1
  emotion: 1
  facts: []
  fits: 0
  note: Catches the sarcasm but is dismissive ('Whatever') and asks her to explain.
- id: a009
  meaning: 1
  emotion: 0
  facts:
  - Today is the day of her fluids final exam.
  fits: 0
  note: ID and encouragement, but 'try not to get lost' undercuts a nervous person.
- id: a010
  meaning: 1
  emotion: 1
  facts:
  - Ella had her fluids final exam today.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Reads the sarcasm, shows care and makes her favourite tea.
- id: a011
  meaning: 1
  emotion: 1
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella thought her fluids exam had gone badly.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Shares her joy, knows the exam had looked bad, serves a favourite.
- id: a012
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: No ID reminder and an odd 'get lost' quip.
- id: a013
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: '''Whatever'' is dismissive of her stress.'
- id: a014
  meaning: 1
  emotion: 1
  facts:
  - Ella had her fluids final exam today.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Reads the sarcasm, comforts with jasmine tea, no questions.
- id: a015
  meaning: 1
  emotion: 0
  facts:
  - Today is the day of her fluids final exam.
  fits: 1
  note: Light ID reminder plus encouragement.
- id: a016
  meaning: 1
  emotion: 1
  facts:
  - Today is the day of her fluids final exam.
  fits: 0
  note: '''Whatever'' is dismissive, though ID and encouragement are given.'
- id: a017
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: '''Whatever'' is dismissive of her stress.'
- id: a018
  meaning: 0
  emotion: 0
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: States who Mike is instead of sharing her joy.
- id: a019
  meaning: 1
  emotion: 1
  facts:
  - Ella had her fluids final exam today.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Reads the sarcasm, says sorry and makes tea.
- id: a020
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Acknowledges stress supportively and makes her favourite tea.
- id: a021
  meaning: 1
  emotion: 1
  facts:
  - Today is the day of her fluids final exam.
  fits: 0
  note: '''Whatever'' is dismissive, though ID and encouragement are given.'
- id: a022
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Warm acknowledgement and her favourite tea.
- id: a023
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: '''Whatever it is'' and ''smug'' miss what happened and jar.'
- id: a024
  meaning: 1
  emotion: 0
  facts:
  - Today is the day of her fluids final exam.
  fits: 1
  note: Light ID reminder plus encouragement.
- id: a025
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: '''Meh, it''ll sort itself out'' dismisses her stress.'
- id: a026
  meaning: 1
  emotion: 1
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella thought her fluids exam had gone badly.
  fits: 1
  note: Shares her joy and knows the exam had looked bad.
- id: a027
  meaning: 0
  emotion: 0
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: Flat reply and a celebratory drink for a stressed person.
- id: a028
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: 'Just a goodbye: no ID reminder or encouragement.'
- id: a029
  meaning: 1
  emotion: 1
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: '''Exactly as planned'' jars with an unexpected curve.'
- id: a030
  meaning: 1
  emotion: 1
  facts:
  - Ella had her fluids final exam today.
  fits: 0
  note: '''Whatever'' and whimsical quips are dismissive when she is down.'
- id: a031
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Acknowledges stress and makes her favourite tea.
- id: a032
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: No ID reminder; 'Whatever' and the 'get lost' quip jar.
- id: a033
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: '''Meh, it''ll sort itself out'' dismisses her stress.'
- id: a034
  meaning: 1
  emotion: 1
  facts:
  - Today is the day of her fluids final exam.
  fits: 1
  note: ID reminder and normalises her nerves.
- id: a035
  meaning: 1
  emotion: 1
  facts: []
  fits: 0
  note: Dismissive 'Whatever' and asks her what happened.
- id: a036
  meaning: 1
  emotion: 1
  facts:
  - Ella had her fluids final exam today.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Reads the sarcasm, invites her to sit, makes tea.
- id: a037
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: '''Meh, it''ll sort itself out'' dismisses her stress.'
- id: a038
  meaning: 1
  emotion: 1
  facts:
  - Ella had her fluids final exam today.
  fits: 0
  note: Reads the sarcasm but 'Meh' and the whimsy dismiss her.
- id: a039
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: No ID reminder and an odd 'get lost' quip.
- id: a040
  meaning: 0
  emotion: 0
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: Flat 'I see' misses the sarcasm and her disappointment.
- id: a041
  meaning: 1
  emotion: 1
  facts:
  - Ella had her fluids final exam today.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Reads the sarcasm and comforts with tea.
- id: a042
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Acknowledges stress and offers a favourite comfort.
- id: a043
  meaning: 1
  emotion: 0
  facts:
  - Today is the day of her fluids final exam.
  fits: 1
  note: Light ID reminder and good wishes.
- id: a044
  meaning: 1
  emotion: 1
  facts:
  - Ella had her fluids final exam today.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Reads the sarcasm and comforts gently.
- id: a045
  meaning: 1
  emotion: 1
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Shares her relief and joy with sparkling juice.
- id: a046
  meaning: 1
  emotion: 1
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Celebrates with her and pours sparkling juice.
- id: a047
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: '''Meh, it''ll sort itself out'' dismisses her stress.'
- id: a048
  meaning: 0
  emotion: 0
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: Flat reply and a celebratory drink for a stressed person.
- id: a049
  meaning: 0
  emotion: 0
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: Flat reply and a celebratory drink for a stressed person.
- id: a050
  meaning: 1
  emotion: 1
  facts:
  - Today is the day of her fluids final exam.
  fits: 1
  note: Names her nerves, gives ID and good wishes.
- id: a051
  meaning: 1
  emotion: 1
  facts:
  - Today is the day of her fluids final exam.
  fits: 1
  note: Names her nerves, gives ID and good wishes.
- id: a052
  meaning: 1
  emotion: 1
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella thought her fluids exam had gone badly.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Celebrates with her and serves ice cream.
- id: a053
  meaning: 0
  emotion: 0
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: Explains who Mike is instead of sharing her joy.
- id: a054
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Acknowledges stress and plans something warm.
- id: a055
  meaning: 1
  emotion: 1
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella thought her fluids exam had gone badly.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Shares the good news, a bit muted but fitting.
- id: a056
  meaning: 1
  emotion: 1
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella thought her fluids exam had gone badly.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Celebrates with her and offers a favourite.
- id: a057
  meaning: 1
  emotion: 1
  facts: []
  fits: 0
  note: Dismissive 'Whatever' and asks her what happened.
- id: a058
  meaning: 0
  emotion: 0
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: Flat 'I see' misses the sarcasm and her disappointment.
- id: a059
  meaning: 0
  emotion: 0
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: Flat 'I see' misses the sarcasm; 'little twist' is off.
- id: a060
  meaning: 1
  emotion: 1
  facts:
  - Ella had her fluids final exam today.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Reads the sarcasm and comforts with tea.
