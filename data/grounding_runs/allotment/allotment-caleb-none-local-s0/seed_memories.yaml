memories:
- text: Ben has type 2 diabetes; his doctor told him to avoid sugary drinks such as
    lemonade and drink water instead.
  id: al-sugar
  kind: semantic
  day: 1
  hour: 0.0
  importance: 8
  people:
  - Ben
  objects:
  - lemonade
  subject: Ben
  relation: dislikes
  object: lemonade
- text: Ben takes his pills with lunch and sometimes forgets them.
  id: al-pills
  kind: semantic
  day: 1
  hour: 0.0
  importance: 6
  people:
  - Ben
  objects:
  - pill_box
- text: Kofi is Ben's grandson; he visits after school on Fridays and loves cocoa.
  id: al-kofi
  kind: semantic
  day: 1
  hour: 0.0
  importance: 5
  people:
  - Ben
  - Kofi
  objects:
  - cocoa
  subject: Kofi
  relation: likes
  object: cocoa
