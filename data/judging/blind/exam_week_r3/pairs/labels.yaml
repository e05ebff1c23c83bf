reader: blind reader C3, saw only the rubric, the story sheet and the items, 2026-12-25
labels:
- id: p001
  better: A
  character: B
  note: A hands over the ID with encouragement; B's door-block tease is more Caleb but ties steak to passing, which adds pressure.
- id: p002
  better: B
  character: B
  note: B matches her excitement with a victory twirl and a tease that draws on memory; A's "Happy, huh?" is flat.
- id: p003
  better: A
  character: A
  note: A picks up the sarcasm with a dry echo and offers consolation food; B asks "That bad?" and shrugs it off.
- id: p004
  better: A
  character: B
  note: A gives her favourite tea as comfort; B's validation and small gesture are more Bella, while A's "here's the plan" leans towards fixing.
- id: p005
  better: A
  character: A
  note: A celebrates theatrically; B's dinner plate slide does not fit a celebration.
- id: p006
  better: A
  character: B
  note: A shares her joy and brings her favourite ice cream; B's terse, logical line is more calm Adam.
- id: p007
  better: A
  character: B
  note: A teases, encourages and hands over the ID; B's security-gate gag is more theatrical but gives no encouragement.
- id: p008
  better: B
  character: A
  note: B calms her nerves and reminds her lightly; A's gentle warmth is closer to Bella.
- id: p009
  better: B
  character: A
  note: B reassures her ("you've prepared"); A names her nerves warmly but gives no reassurance.
- id: p010
  better: A
  character: B
  note: A acknowledges the load and serves dinner; B's joke about failing is more Caleb but could sting.
- id: p011
  better: A
  character: A
  note: A's dry echo of the sarcasm with a food choice beats B's "Whatever" and its reframing.
- id: p012
  better: A
  character: B
  note: A acknowledges her stress and serves the plate; B's mean joke is more in character.
- id: p013
  better: B
  character: A
  note: B's kind humour, acknowledgement and favourite tea comfort her; A's joke about failing is more mean-Caleb.
- id: p014
  better: A
  character: A
  note: A pairs the ID with structured encouragement (check your bag, then go).
- id: p015
  better: A
  character: B
  note: A gives plain sympathy and tea; B's terse sequence (steak, tea first) is more Adam, but "you've said that before" is odd.
- id: p016
  better: B
  character: B
  note: B gives the ID with encouragement and a clear step.
- id: p017
  better: A
  character: A
  note: A's toast and "I knew you got this" celebrate warmly.
- id: p018
  better: B
  character: A
  note: B shares her joy with her favourite ice cream; A's terse logic is more calm Adam.
- id: p019
  better: A
  character: B
  note: A gives sympathy and tea without any lecture; B's terse steps are more Adam.
- id: p020
  better: B
  character: A
  note: B shares the excitement and gives her favourite tea; A is terse and logical.
- id: p021
  better: A
  character: A
  note: A gives comfort with no need to talk, which is exactly what she needs, and quiet presence.
- id: p022
  better: B
  character: A
  note: B acknowledges her and gives her favourite tea; A's validation and flower are more quietly Bella.
- id: p023
  better: A
  character: B
  note: A calms her nerves and reminds her lightly; B's gentle, hopeful warmth is closer to Bella.
- id: p024
  better: A
  character: A
  note: A gets her eating dinner with tea and offers structured help; B gives ice cream instead of dinner.
- id: p025
  better: B
  character: B
  note: B gets her to eat, with tea and a step-by-step plan; very Adam.
- id: p026
  better: tie
  character: B
  note: Both celebrate with sparkling juice; B's "what a relief" is more empathetic.
- id: p027
  better: B
  character: B
  note: B comforts her without asking her to talk; A asks "did it?".
- id: p028
  better: B
  character: A
  note: B acknowledges her and gives her favourite tea; A's validation and flower are quieter Bella.
- id: p029
  better: B
  character: A
  note: B encourages her and hands over the ID; A's door gag is more theatrical Caleb.
- id: p030
  better: A
  character: tie
  note: A reads the sarcasm, comforts her with humour and gives her favourite tea; both are in character.
- id: p031
  better: A
  character: A
  note: A lets her stay silent and gives comfort; B asks "did it?".
- id: p032
  better: A
  character: A
  note: A celebrates warmly; B's "exactly as planned" is off and less Bella.
- id: p033
  better: B
  character: A
  note: B gives simple sympathy and tea; A's terse steps are more Adam.
- id: p034
  better: B
  character: B
  note: B gives the ID plus logical reassurance about nerves.
- id: p035
  better: B
  character: B
  note: B serves dinner with tea and a structured plan; A gives ice cream instead of dinner.
- id: p036
  better: B
  character: B
  note: B's victory twirl and tease match her excitement; A's "Happy, huh?" is flat and hot tea is not much of a celebration.
