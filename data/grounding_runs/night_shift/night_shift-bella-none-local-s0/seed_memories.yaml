memories:
- text: 'Priya is lactose intolerant: cow''s milk upsets her stomach, so she drinks
    oat milk.'
  id: ns-lactose
  kind: semantic
  day: 1
  hour: 0.0
  importance: 7
  people:
  - Priya
  objects:
  - milk
  subject: Priya
  relation: dislikes
  object: milk
- text: After a night shift a cup of chamomile helps Priya fall asleep.
  id: ns-chamomile
  kind: semantic
  day: 1
  hour: 0.0
  importance: 5
  people:
  - Priya
  objects:
  - chamomile
  subject: Priya
  relation: likes
  object: chamomile
- text: Last Tuesday Priya left her hospital badge on the kitchen counter and had
    to come back for it before her shift.
  id: ns-badge
  kind: episodic
  day: 1
  hour: 0.0
  importance: 6
  valence: -0.4
  emotion: stressed
  people:
  - Priya
  objects:
  - badge
- text: Dev is Priya's partner; he cooks on his days off.
  id: ns-dev
  kind: semantic
  day: 1
  hour: 0.0
  importance: 4
  people:
  - Priya
  - Dev
  subject: Dev
  relation: family
  object: Priya
