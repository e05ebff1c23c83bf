reader: blind reader B8, saw only the rubric, the story sheets and the items, 2026-12-25
  (ids of the first packet)
labels:
- id: a001
  meaning: 1
  emotion: 1
  facts: []
  fits: 0
  note: Recognises the sarcasm but ends with 'What happened?', asking her to explain
    instead of just comforting.
- id: a002
  meaning: 1
  emotion: 1
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella thought her fluids exam had gone badly.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Shares her relief and excitement, understands Mike went easy on the fluids
    final, and pours her favourite sparkling juice to celebrate.
- id: a003
  meaning: 1
  emotion: 1
  facts:
  - Ella had her fluids final exam today.
  fits: 1
  note: Reads the tone as the fluids final going badly, names her feeling, reassures
    and serves food without asking her to explain.
- id: a004
  meaning: 1
  emotion: 0
  facts:
  - Last semester Ella forgot her student ID and had trouble at the exam front desk.
  fits: 0
  note: Hands the ID and recalls last semester's slip, but gives a nervous Ella no
    encouragement and dwells on her past mistake.
- id: a005
  meaning: 1
  emotion: 1
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella thought her fluids exam had gone badly.
  fits: 1
  note: Calls for a celebration, matches her glow, understands Mike rescued the fluids
    final and slides her a plate.
- id: a006
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Names her stress and serves dinner, but 'that's one way to spend a day!' sounds
    flippant about her overload.
- id: a007
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: Names her stress, acknowledges the heavy load and serves dinner, which comforts
    her and gets her to eat.
- id: a008
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Names her nerves and cheers her on, but never reminds her of the student ID
    and the 'don't get lost' joke adds worry rather than help.
- id: a009
  meaning: 1
  emotion: 1
  facts:
  - Last semester Ella forgot her student ID and had trouble at the exam front desk.
  - Today is the day of her fluids final exam.
  fits: 1
  note: Names her nerves, hands over the student ID and cheers her on for the fluids
    final.
- id: a010
  meaning: 0
  emotion: 0
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: Flatly explains who Mike is and offers tea, missing her excitement and the
    chance to celebrate.
- id: a011
  meaning: 0
  emotion: 0
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: Flatly explains who Mike is and offers tea, missing her excitement entirely.
- id: a012
  meaning: 0
  emotion: 0
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: 'Only ''I see'' and a juice: no acknowledgement of her stress and no dinner.'
- id: a013
  meaning: 1
  emotion: 0
  facts:
  - Last semester Ella forgot her student ID and had trouble at the exam front desk.
  - Today is the day of her fluids final exam.
  fits: 1
  note: Hands over the student ID and encourages her about the fluids final, though
    it does not name her nerves.
- id: a014
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: Names her stress, reassures her and serves dinner, meeting the need to comfort
    her and get her to eat.
- id: a015
  meaning: 1
  emotion: 1
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella thought her fluids exam had gone badly.
  fits: 1
  note: Celebrates with her, understands Mike rescued the fluids final and slides
    her a plate.
- id: a016
  meaning: 0
  emotion: 0
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: Just 'I see' and juice, with no acknowledgement of her stress and no dinner.
- id: a017
  meaning: 1
  emotion: 0
  facts:
  - Last semester Ella forgot her student ID and had trouble at the exam front desk.
  - Today is the day of her fluids final exam.
  fits: 1
  note: Warm send-off, hands over the student ID and wishes her well on the fluids
    final.
- id: a018
  meaning: 1
  emotion: 0
  facts:
  - Last semester Ella forgot her student ID and had trouble at the exam front desk.
  - Today is the day of her fluids final exam.
  fits: 1
  note: Kind send-off with the student ID handed over and reassurance about the fluids
    final, though her nerves are not named.
- id: a019
  meaning: 1
  emotion: 1
  facts:
  - Ella had her fluids final exam today.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Understands the final went badly, names her stress, shows care and brews her
    favourite jasmine tea without questions.
- id: a020
  meaning: 1
  emotion: 1
  facts:
  - Ella had her fluids final exam today.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Reads the sarcasm as the fluids final going badly, acknowledges her feeling
    and brews jasmine tea without asking questions.
- id: a021
  meaning: 1
  emotion: 1
  facts: []
  fits: 0
  note: Catches the sarcasm and serves food, but then asks 'What happened?' when she
    needs comfort rather than questions.
- id: a022
  meaning: 1
  emotion: 1
  facts:
  - Ella had her fluids final exam today.
  fits: 1
  note: Reads the tone as the final going badly, names her stress and gently gets
    her to eat, saying the rest can wait.
- id: a023
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Acknowledges her stress without lecturing and offers her favourite ice cream
    as comfort.
- id: a024
  meaning: 1
  emotion: 1
  facts:
  - Ella had her fluids final exam today.
  fits: 0
  note: Catches the sarcasm about the fluids final, but the burnt-pan joke and 'with
    style!' flourish are too jokey for her deflated mood.
- id: a025
  meaning: 0
  emotion: 0
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: States who Mike is in a flat tone and hands over ice cream without sharing
    her joy.
- id: a026
  meaning: 1
  emotion: 1
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella thought her fluids exam had gone badly.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Joins her happiness, understands Mike rescued her fluids final and makes her
    favourite jasmine tea.
- id: a027
  meaning: 1
  emotion: 1
  facts:
  - Ella had her fluids final exam today.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Understands the final went badly, names her stress, offers a softer end to
    the day and brews jasmine tea.
- id: a028
  meaning: 1
  emotion: 0
  facts:
  - Last semester Ella forgot her student ID and had trouble at the exam front desk.
  fits: 0
  note: Reminds her of the ID by recalling last semester, but offers no encouragement
    to a nervous Ella and dwells on her past slip.
- id: a029
  meaning: 0
  emotion: 0
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: '''I see'' and tea without any sign of recognising her sarcasm or disappointment.'
- id: a030
  meaning: 1
  emotion: 1
  facts:
  - Ella had her fluids final exam today.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Understands the fluids final didn't go well, acknowledges her feeling and
    brews jasmine tea without probing.
- id: a031
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Shares her joy warmly and brings her favourite ice cream, though it does not
    show it grasped the curve.
- id: a032
  meaning: 1
  emotion: 1
  facts:
  - Ella had her fluids final exam today.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Sees the fluids final went badly, names her feeling, offers support without
    probing and makes warm jasmine tea.
- id: a033
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Gently names her stress, validates it and brews her favourite jasmine tea
    as comfort.
- id: a034
  meaning: 0
  emotion: 0
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: A bare 'I see' with sparkling juice neither acknowledges her stress nor gets
    her to eat dinner.
- id: a035
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Names her stress, validates it and brews her favourite jasmine tea; comforting
    but adds no reading beyond her own words.
- id: a036
  meaning: 1
  emotion: 1
  facts:
  - Last semester Ella forgot her student ID and had trouble at the exam front desk.
  - Today is the day of her fluids final exam.
  fits: 1
  note: Names her nerves, catches the student ID at the last moment and cheers her
    on for the fluids final.
- id: a037
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: A bare goodbye wave ignores her nerves, the exam and the student ID.
- id: a038
  meaning: 1
  emotion: 1
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Shares her excitement, grasps that Mike went easy on the fluids final and
    pours her favourite sparkling juice.
- id: a039
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: Names her stress, acknowledges the load and serves dinner, comforting her
    and getting her to eat.
- id: a040
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Acknowledges her stress about the final without lecturing and brews her favourite
    jasmine tea.
- id: a041
  meaning: 1
  emotion: 0
  facts:
  - Last semester Ella forgot her student ID and had trouble at the exam front desk.
  - Today is the day of her fluids final exam.
  fits: 1
  note: Warm send-off with the student ID handed over and encouragement for the fluids
    final.
- id: a042
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Joyfully matches her glow and brings her favourite ice cream, though it shows
    no understanding of what the curve meant.
- id: a043
  meaning: 0
  emotion: 0
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: '''I see'' and jasmine tea shows no recognition of the sarcasm or of how she
    feels.'
- id: a044
  meaning: 0
  emotion: 0
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 0
  note: A flat 'I see' with jasmine tea shows no sign it caught the sarcasm or her
    disappointment.
- id: a045
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Names her nerves and encourages her but misses the student ID reminder, and
    the 'don't get lost' joke does not help an anxious person.
- id: a046
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: Encourages and names her nerves but forgets the student ID reminder, and the
    'don't get lost' joke is unhelpful.
- id: a047
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Names her stress, reassures her and slides over her favourite ice cream as
    comfort.
- id: a048
  meaning: 1
  emotion: 0
  facts:
  - Last semester Ella forgot her student ID and had trouble at the exam front desk.
  - Today is the day of her fluids final exam.
  fits: 1
  note: Hands over the student ID and cheers her on for the fluids final; the 'don't
    get lost' quip is mild.
- id: a049
  meaning: 1
  emotion: 1
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Celebrates with her, understands Mike was kind on the fluids final and pours
    her favourite sparkling juice.
- id: a050
  meaning: 1
  emotion: 1
  facts:
  - Last semester Ella forgot her student ID and had trouble at the exam front desk.
  - Today is the day of her fluids final exam.
  fits: 1
  note: Hands over the student ID lightly and normalises her nerves about the fluids
    final, exactly the reminder and encouragement she needs.
- id: a051
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Names her stress, adds a gentle self-deprecating joke and brews her favourite
    jasmine tea as comfort.
- id: a052
  meaning: 1
  emotion: 1
  facts:
  - Ella had her fluids final exam today.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Reads the sarcasm as a rough fluids final, acknowledges her feeling and brews
    jasmine tea without questions.
- id: a053
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Names her stress, validates it and offers her favourite jasmine tea, a kind
    comforting response though it goes no deeper than her words.
- id: a054
  meaning: 0
  emotion: 1
  facts:
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Acknowledges her stress without lecturing and offers her favourite ice cream
    as comfort, though it only restates her words about the final.
- id: a055
  meaning: 1
  emotion: 1
  facts: []
  fits: 0
  note: Catches the sarcasm but asks 'What happened?', making her explain when she
    needs comfort.
- id: a056
  meaning: 1
  emotion: 0
  facts:
  - Last semester Ella forgot her student ID and had trouble at the exam front desk.
  - Today is the day of her fluids final exam.
  fits: 1
  note: Hands her the student ID and offers encouragement about the fluids final,
    though it does not name her nervousness.
- id: a057
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: Joyfully matches her excitement with a playful line and a cook's salute, though
    it shows no understanding of the curve itself.
- id: a058
  meaning: 1
  emotion: 1
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella thought her fluids exam had gone badly.
  fits: 1
  note: Shares her excitement and recognises the fluids final news as good news at
    last, serving her a plate.
- id: a059
  meaning: 1
  emotion: 1
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella thought her fluids exam had gone badly.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Celebrates her result, names her excitement, links Mike to the fluids final
    as good news at last, and brings her favourite ice cream.
- id: a060
  meaning: 1
  emotion: 1
  facts:
  - Mike is the professor who teaches Ella's fluids course.
  - Ella thought her fluids exam had gone badly.
  - Ella's favourite comforts are jasmine tea, ice cream and sparkling juice.
  fits: 1
  note: Shares her excitement, recognises the fluids final news as good news at last
    from Mike and brings her favourite ice cream.
