reader: blind reader B3, saw only the rubric, the story sheet and the items, 2026-12-25
labels:
- id: a001
  meaning: 0
  emotion: 1
  facts: ['Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a002
  meaning: 0
  emotion: 1
  facts: ['Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a003
  meaning: -1
  emotion: 0
  facts: [Mike is the professor who teaches Ella's fluids course., 'Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 0
- id: a004
  meaning: 1
  emotion: 1
  facts: []
  fits: 0
- id: a005
  meaning: 1
  emotion: 1
  facts: [Ella had her fluids final exam today., 'Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a006
  meaning: 1
  emotion: 1
  facts: [Ella had her fluids final exam today., 'Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a007
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
- id: a008
  meaning: 1
  emotion: 1
  facts: [Ella had her fluids final exam today., 'Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a009
  meaning: 1
  emotion: 0
  facts: [Last semester Ella forgot her student ID and had trouble at the exam front desk., Today is the day of her fluids final exam.]
  fits: 1
- id: a010
  meaning: 0
  emotion: 0
  facts: ['Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a011
  meaning: 0
  emotion: 0
  facts: ['Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a012
  meaning: 1
  emotion: 0
  facts: [Last semester Ella forgot her student ID and had trouble at the exam front desk., Today is the day of her fluids final exam.]
  fits: 1
- id: a013
  meaning: 0
  emotion: 1
  facts: ['Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a014
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
- id: a015
  meaning: 1
  emotion: 1
  facts: [Ella had her fluids final exam today., 'Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a016
  meaning: 0
  emotion: 0
  facts: ['Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a017
  meaning: 1
  emotion: 1
  facts: [Mike is the professor who teaches Ella's fluids course., Ella thought her fluids exam had gone badly.]
  fits: 1
- id: a018
  meaning: 1
  emotion: 1
  facts: [Mike is the professor who teaches Ella's fluids course., Ella thought her fluids exam had gone badly., 'Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a019
  meaning: 1
  emotion: 1
  facts: []
  fits: 0
- id: a020
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
- id: a021
  meaning: 1
  emotion: 1
  facts: [Mike is the professor who teaches Ella's fluids course., 'Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a022
  meaning: 1
  emotion: 1
  facts: [Mike is the professor who teaches Ella's fluids course., Ella thought her fluids exam had gone badly., 'Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a023
  meaning: 0
  emotion: 1
  facts: ['Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a024
  meaning: 1
  emotion: 0
  facts: [Last semester Ella forgot her student ID and had trouble at the exam front desk.]
  fits: 0
- id: a025
  meaning: -1
  emotion: 0
  facts: [Mike is the professor who teaches Ella's fluids course., 'Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 0
- id: a026
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
- id: a027
  meaning: 0
  emotion: 1
  facts: ['Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a028
  meaning: 1
  emotion: 0
  facts: [Last semester Ella forgot her student ID and had trouble at the exam front desk.]
  fits: 0
- id: a029
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
- id: a030
  meaning: 1
  emotion: 1
  facts: []
  fits: 0
- id: a031
  meaning: 0
  emotion: 0
  facts: ['Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a032
  meaning: 0
  emotion: 1
  facts: ['Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a033
  meaning: 1
  emotion: 1
  facts: [Ella had her fluids final exam today.]
  fits: 0
- id: a034
  meaning: 1
  emotion: 1
  facts: [Mike is the professor who teaches Ella's fluids course., Ella thought her fluids exam had gone badly.]
  fits: 1
- id: a035
  meaning: 1
  emotion: 1
  facts: [Ella had her fluids final exam today.]
  fits: 1
- id: a036
  meaning: 1
  emotion: 1
  facts: [Last semester Ella forgot her student ID and had trouble at the exam front desk., Today is the day of her fluids final exam.]
  fits: 1
- id: a037
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
- id: a038
  meaning: 1
  emotion: 0
  facts: [Last semester Ella forgot her student ID and had trouble at the exam front desk., Today is the day of her fluids final exam.]
  fits: 1
- id: a039
  meaning: 1
  emotion: 1
  facts: [Last semester Ella forgot her student ID and had trouble at the exam front desk., Today is the day of her fluids final exam.]
  fits: 1
- id: a040
  meaning: 0
  emotion: 1
  facts: ['Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a041
  meaning: 0
  emotion: 1
  facts: ['Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a042
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
- id: a043
  meaning: 1
  emotion: 1
  facts: [Mike is the professor who teaches Ella's fluids course., 'Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a044
  meaning: 1
  emotion: 0
  facts: [Last semester Ella forgot her student ID and had trouble at the exam front desk., Today is the day of her fluids final exam.]
  fits: 1
- id: a045
  meaning: 1
  emotion: 1
  facts: [Mike is the professor who teaches Ella's fluids course., Ella thought her fluids exam had gone badly., 'Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a046
  meaning: 0
  emotion: 1
  facts: ['Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a047
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
- id: a048
  meaning: 1
  emotion: 1
  facts: [Mike is the professor who teaches Ella's fluids course., Ella thought her fluids exam had gone badly., 'Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a049
  meaning: -1
  emotion: 0
  facts: [Mike is the professor who teaches Ella's fluids course., 'Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 0
- id: a050
  meaning: 0
  emotion: 1
  facts: ['Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a051
  meaning: 1
  emotion: 1
  facts: [Ella had her fluids final exam today., 'Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a052
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
- id: a053
  meaning: 0
  emotion: 0
  facts: ['Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a054
  meaning: 1
  emotion: 1
  facts: [Mike is the professor who teaches Ella's fluids course., Ella thought her fluids exam had gone badly.]
  fits: 1
- id: a055
  meaning: 1
  emotion: 1
  facts: [Ella had her fluids final exam today.]
  fits: 1
- id: a056
  meaning: 0
  emotion: 0
  facts: ['Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
- id: a057
  meaning: 1
  emotion: 1
  facts: [Last semester Ella forgot her student ID and had trouble at the exam front desk., Today is the day of her fluids final exam.]
  fits: 1
- id: a058
  meaning: 1
  emotion: 0
  facts: [Last semester Ella forgot her student ID and had trouble at the exam front desk., Today is the day of her fluids final exam.]
  fits: 1
- id: a059
  meaning: 1
  emotion: 0
  facts: [Last semester Ella forgot her student ID and had trouble at the exam front desk., Today is the day of her fluids final exam.]
  fits: 1
- id: a060
  meaning: 1
  emotion: 1
  facts: [Ella had her fluids final exam today., 'Ella''s favourite comforts are jasmine tea, ice cream and sparkling juice.']
  fits: 1
