kind: pairs
seed: 402
runs:
- data/recorded/exam_week-adam-none-local-s0
- data/recorded/exam_week-adam-none-local-s1
- data/recorded/exam_week-adam-none-local-s2
- data/recorded/exam_week-bella-none-local-s0
- data/recorded/exam_week-bella-none-local-s1
- data/recorded/exam_week-bella-none-local-s2
- data/recorded/exam_week-caleb-none-local-s0
- data/recorded/exam_week-caleb-none-local-s1
- data/recorded/exam_week-caleb-none-local-s2
key:
  p001:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: II
    A: ours
    B: paper
  p002:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: IV
    A: ours
    B: paper
  p003:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: III
    A: paper
    B: ours
  p004:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: I
    A: ours
    B: paper
  p005:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: IV
    A: paper
    B: ours
  p006:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: IV
    A: ours
    B: paper
  p007:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: II
    A: ours
    B: paper
  p008:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: II
    A: ours
    B: paper
  p009:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: II
    A: ours
    B: paper
  p010:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: I
    A: ours
    B: paper
  p011:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: III
    A: paper
    B: ours
  p012:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: I
    A: ours
    B: paper
  p013:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: I
    A: paper
    B: ours
  p014:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: II
    A: ours
    B: paper
  p015:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: III
    A: ours
    B: paper
  p016:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: II
    A: paper
    B: ours
  p017:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: IV
    A: paper
    B: ours
  p018:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: IV
    A: paper
    B: ours
  p019:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: III
    A: ours
    B: paper
  p020:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: IV
    A: paper
    B: ours
  p021:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: III
    A: paper
    B: ours
  p022:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: I
    A: paper
    B: ours
  p023:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: II
    A: paper
    B: ours
  p024:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: I
    A: paper
    B: ours
  p025:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: I
    A: ours
    B: paper
  p026:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: IV
    A: paper
    B: ours
  p027:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: III
    A: ours
    B: paper
  p028:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: I
    A: paper
    B: ours
  p029:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: II
    A: paper
    B: ours
  p030:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: III
    A: ours
    B: paper
  p031:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: III
    A: paper
    B: ours
  p032:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: IV
    A: paper
    B: ours
  p033:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: III
    A: paper
    B: ours
  p034:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: II
    A: paper
    B: ours
  p035:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: I
    A: ours
    B: paper
  p036:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: IV
    A: ours
    B: paper
