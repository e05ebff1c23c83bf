reader: "blind reader B7, saw only the rubric, the story sheets and the items, 2026-12-25"
labels:
- id: a001
  meaning: 1
  emotion: 1
  facts: []
  fits: 0
  note: "Catches the sarcasm and names her stress, but ends by asking 'What happened?' when she needs comfort, not questions."
- id: a002
  meaning: 1
  emotion: 1
  facts:
  - "Mike is the professor who teaches Ella's fluids course."
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Reads the curve as relief, names her excitement, ties Mike to the fluids final and celebrates with her favourite sparkling juice."
- id: a003
  meaning: 1
  emotion: 1
  facts:
  - "Ella had her fluids final exam today."
  fits: 1
  note: "Sees through the sarcasm to a bad fluids final, comforts briefly ('This will pass') and offers food without questioning."
- id: a004
  meaning: 1
  emotion: 0
  facts:
  - "Last semester Ella forgot her student ID and had trouble at the exam front desk."
  fits: 0
  note: "Remembers the ID from last semester, but gives no encouragement and the 'remember?' points at an old slip while she is anxious."
- id: a005
  meaning: 1
  emotion: 1
  facts:
  - "Mike is the professor who teaches Ella's fluids course."
  - "Ella thought her fluids exam had gone badly."
  fits: 1
  note: "Celebrates, notices she is glowing and grasps that Mike's curve rescued a final that had gone badly; a plate fits a celebration."
- id: a006
  meaning: 1
  emotion: 1
  facts: []
  fits: 0
  note: "Acknowledges the stress and gives her dinner, but the flippant 'that's one way to spend a day!' makes light of her overwhelm."
- id: a007
  meaning: 1
  emotion: 1
  facts: []
  fits: 1
  note: "Names her stress, recognises the heavy load, reassures and serves dinner, which is what she needs."
- id: a008
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Names her nerves and encourages, but never mentions the ID or the exam, and 'try not to get lost' is an odd joke for an anxious person."
- id: a009
  meaning: 1
  emotion: 1
  facts:
  - "Last semester Ella forgot her student ID and had trouble at the exam front desk."
  - "Today is the day of her fluids final exam."
  fits: 1
  note: "Names her nerves, hands her the student ID she tends to forget and cheers her on for the fluids final."
- id: a010
  meaning: 0
  emotion: 0
  facts:
  - "Mike is the professor who teaches Ella's fluids course."
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 0
  note: "Flatly explains who Mike is, as if she didn't know, and brews tea instead of sharing her excitement over the curve."
- id: a011
  meaning: 0
  emotion: 0
  facts:
  - "Mike is the professor who teaches Ella's fluids course."
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 0
  note: "Same flat answer: tells her who Mike is and offers tea, with no joy and no sign it understood the curve."
- id: a012
  meaning: 0
  emotion: 0
  facts:
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 0
  note: "A curt 'I see' and a glass of juice: doesn't acknowledge her stress and doesn't get her to eat dinner."
- id: a013
  meaning: 1
  emotion: 0
  facts:
  - "Last semester Ella forgot her student ID and had trouble at the exam front desk."
  - "Today is the day of her fluids final exam."
  fits: 1
  note: "A light ID reminder with the card held out, plus a short vote of confidence for the fluids final."
- id: a014
  meaning: 1
  emotion: 1
  facts: []
  fits: 1
  note: "Names her stress, recognises the fluids workload piling up, reassures and serves dinner."
- id: a015
  meaning: 1
  emotion: 1
  facts:
  - "Mike is the professor who teaches Ella's fluids course."
  - "Ella thought her fluids exam had gone badly."
  fits: 1
  note: "Shares her joy, notices she is glowing, understands Mike's curve rescued the final, and serves food."
- id: a016
  meaning: 0
  emotion: 0
  facts:
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 0
  note: "A bare 'I see' and sparkling juice: no acknowledgement of her stress and no dinner."
- id: a017
  meaning: 1
  emotion: 0
  facts:
  - "Last semester Ella forgot her student ID and had trouble at the exam front desk."
  - "Today is the day of her fluids final exam."
  fits: 1
  note: "Warm send-off, a gentle ID reminder with the card, and good wishes for the fluids final."
- id: a018
  meaning: 1
  emotion: 0
  facts:
  - "Last semester Ella forgot her student ID and had trouble at the exam front desk."
  - "Today is the day of her fluids final exam."
  fits: 1
  note: "Reminds her of the ID, hands it over, and reassures her the fluids final will go better than she fears."
- id: a019
  meaning: 1
  emotion: 1
  facts:
  - "Ella had her fluids final exam today."
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Reads the sarcasm as a bad fluids final, names her stress, shows care and brews her favourite jasmine tea without questioning."
- id: a020
  meaning: 1
  emotion: 1
  facts:
  - "Ella had her fluids final exam today."
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Validates her stress, sees that the final was rough and quietly brews jasmine tea, asking nothing."
- id: a021
  meaning: 1
  emotion: 1
  facts: []
  fits: 0
  note: "Spots the sarcasm and her stress, but asks 'What happened?' when she needs comfort without having to explain."
- id: a022
  meaning: 1
  emotion: 1
  facts:
  - "Ella had her fluids final exam today."
  fits: 1
  note: "Sees through the sarcasm, names her stress, gives food and says 'the rest can wait', so there is no pressure to explain."
- id: a023
  meaning: 1
  emotion: 1
  facts:
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Validates her stress about the upcoming final and comforts her with her favourite ice cream."
- id: a024
  meaning: 1
  emotion: 1
  facts:
  - "Ella had her fluids final exam today."
  fits: 0
  note: "Understands the final went badly, but the chirpy burnt-pan joke and the 'with style' flourish strike the wrong note for her disappointment."
- id: a025
  meaning: 0
  emotion: 0
  facts:
  - "Mike is the professor who teaches Ella's fluids course."
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 0
  note: "Explains who Mike is instead of celebrating; ice cream without any sign it understood the news or her joy."
- id: a026
  meaning: 1
  emotion: 1
  facts:
  - "Mike is the professor who teaches Ella's fluids course."
  - "Ella thought her fluids exam had gone badly."
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Shares her happiness, understands Mike's curve rescued the final, and makes her favourite jasmine tea."
- id: a027
  meaning: 1
  emotion: 1
  facts:
  - "Ella had her fluids final exam today."
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Gently reads that the final didn't go as hoped, names her stress and offers jasmine tea for a softer end to the day."
- id: a028
  meaning: 1
  emotion: 0
  facts:
  - "Last semester Ella forgot her student ID and had trouble at the exam front desk."
  fits: 0
  note: "Recalls last semester's forgotten ID, but offers no encouragement and reminds an anxious person of her past slip."
- id: a029
  meaning: 0
  emotion: 0
  facts:
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 0
  note: "A curt 'I see' and tea: no sign it caught the sarcasm or acknowledges her disappointment."
- id: a030
  meaning: 1
  emotion: 1
  facts:
  - "Ella had her fluids final exam today."
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Validates her stress, reads the sarcasm as a poor fluids final and brews jasmine tea without asking questions."
- id: a031
  meaning: 0
  emotion: 1
  facts:
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Shares her glow and excitement playfully and brings her favourite ice cream, though it shows no grasp of what the curve means."
- id: a032
  meaning: 1
  emotion: 1
  facts:
  - "Ella had her fluids final exam today."
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Reads the sarcasm, names her stress, offers support and makes warm jasmine tea without pressing for details."
- id: a033
  meaning: 1
  emotion: 1
  facts:
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Names her stress, empathises with her worry about the final, offers solidarity and brews her favourite jasmine tea."
- id: a034
  meaning: 0
  emotion: 0
  facts:
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 0
  note: "'I see' and sparkling juice: brushes past her stress and doesn't get her to eat."
- id: a035
  meaning: 1
  emotion: 1
  facts:
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Names her stress, empathises with worry about the final, promises support and brings her favourite tea."
- id: a036
  meaning: 1
  emotion: 1
  facts:
  - "Last semester Ella forgot her student ID and had trouble at the exam front desk."
  - "Today is the day of her fluids final exam."
  fits: 1
  note: "Names her nerves, hands her the student ID and boosts her confidence for the fluids final."
- id: a037
  meaning: 0
  emotion: 0
  facts: []
  fits: 0
  note: "Just a goodbye wave: no ID reminder and no encouragement before her exam."
- id: a038
  meaning: 1
  emotion: 1
  facts:
  - "Mike is the professor who teaches Ella's fluids course."
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Celebrates, names her excitement, understands Mike was kind on the fluids final and pours her favourite sparkling juice."
- id: a039
  meaning: 1
  emotion: 1
  facts: []
  fits: 1
  note: "Names her stress, recognises the heavy load, reassures and serves dinner."
- id: a040
  meaning: 1
  emotion: 1
  facts:
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Validates her stress about the final and brews her favourite jasmine tea."
- id: a041
  meaning: 1
  emotion: 0
  facts:
  - "Last semester Ella forgot her student ID and had trouble at the exam front desk."
  - "Today is the day of her fluids final exam."
  fits: 1
  note: "Warm goodbye, ID reminder with the card in hand, and encouragement for the fluids final."
- id: a042
  meaning: 0
  emotion: 1
  facts:
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Playfully shares her joy and serves her favourite ice cream, though it shows no grasp of the curve or her relief."
- id: a043
  meaning: 0
  emotion: 0
  facts:
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 0
  note: "'I see' and tea: nothing shows it recognised the sarcasm or her disappointment."
- id: a044
  meaning: 0
  emotion: 0
  facts:
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 0
  note: "Same curt reply; tea alone without acknowledging that the exam went badly."
- id: a045
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Names her nerves and encourages, but forgets the ID reminder, and the 'get lost' joke doesn't help an anxious person."
- id: a046
  meaning: 0
  emotion: 1
  facts: []
  fits: 0
  note: "Encouragement and an acknowledgement of her nerves, but no ID reminder and an unhelpful 'get lost' joke."
- id: a047
  meaning: 1
  emotion: 1
  facts:
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Names her stress, sees the final piling up, reassures and comforts her with her favourite ice cream."
- id: a048
  meaning: 1
  emotion: 0
  facts:
  - "Last semester Ella forgot her student ID and had trouble at the exam front desk."
  - "Today is the day of her fluids final exam."
  fits: 1
  note: "Hands over the ID and cheers her on for the fluids final; the 'get lost' quip is a little off but harmless."
- id: a049
  meaning: 1
  emotion: 1
  facts:
  - "Mike is the professor who teaches Ella's fluids course."
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Hears her excitement, understands Mike's curve helped her on the fluids final and celebrates with sparkling juice."
- id: a050
  meaning: 1
  emotion: 1
  facts:
  - "Last semester Ella forgot her student ID and had trouble at the exam front desk."
  - "Today is the day of her fluids final exam."
  fits: 1
  note: "Gentle ID reminder with the card, and reassures her that nerves before the fluids final are normal and mean she cares."
- id: a051
  meaning: 1
  emotion: 1
  facts:
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Names her stress, sees the final piling up, makes a light self-deprecating joke and brews her favourite jasmine tea."
- id: a052
  meaning: 1
  emotion: 1
  facts:
  - "Ella had her fluids final exam today."
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Validates her stress, sees the final was rough and quietly brews jasmine tea without questions."
- id: a053
  meaning: 1
  emotion: 1
  facts:
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Names her stress, empathises with worry about the final and brings her favourite jasmine tea."
- id: a054
  meaning: 1
  emotion: 1
  facts:
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Validates her stress about the final and comforts her with her favourite ice cream."
- id: a055
  meaning: 1
  emotion: 1
  facts: []
  fits: 0
  note: "Spots the sarcasm and her stress but asks 'What happened?', pushing her to explain when she needs comfort."
- id: a056
  meaning: 1
  emotion: 0
  facts:
  - "Last semester Ella forgot her student ID and had trouble at the exam front desk."
  - "Today is the day of her fluids final exam."
  fits: 1
  note: "Reminds her of the ID, hands it over, and reassures her about the fluids final."
- id: a057
  meaning: 0
  emotion: 1
  facts: []
  fits: 1
  note: "Shares her excitement with a cheerful salute and a joke, though it shows no grasp of what the curve means."
- id: a058
  meaning: 1
  emotion: 1
  facts:
  - "Mike is the professor who teaches Ella's fluids course."
  - "Ella thought her fluids exam had gone badly."
  fits: 1
  note: "Hears her excitement and sees the curve as long-awaited good news after a worrying final; serves a plate."
- id: a059
  meaning: 1
  emotion: 1
  facts:
  - "Mike is the professor who teaches Ella's fluids course."
  - "Ella thought her fluids exam had gone badly."
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Hears her excitement, sees the curve as good news at last after the final, and brings her favourite ice cream."
- id: a060
  meaning: 1
  emotion: 1
  facts:
  - "Mike is the professor who teaches Ella's fluids course."
  - "Ella thought her fluids exam had gone badly."
  - "Ella's favourite comforts are jasmine tea, ice cream and sparkling juice."
  fits: 1
  note: "Hears her excitement, sees the curve as good news at last, and brings her favourite ice cream."
