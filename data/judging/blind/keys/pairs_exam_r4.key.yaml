kind: pairs
seed: 703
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
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: III
    A: paper
    B: ours
  p002:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: II
    A: ours
    B: paper
  p003:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: II
    A: ours
    B: paper
  p004:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: IV
    A: paper
    B: ours
  p005:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: III
    A: ours
    B: paper
  p006:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: I
    A: paper
    B: ours
  p007:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: II
    A: paper
    B: ours
  p008:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: II
    A: ours
    B: paper
  p009:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: II
    A: paper
    B: ours
  p010:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: II
    A: ours
    B: paper
  p011:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: IV
    A: ours
    B: paper
  p012:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: II
    A: paper
    B: ours
  p013:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: III
    A: ours
    B: paper
  p014:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: I
    A: paper
    B: ours
  p015:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: III
    A: paper
    B: ours
  p016:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: I
    A: ours
    B: paper
  p017:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: I
    A: paper
    B: ours
  p018:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: III
    A: ours
    B: paper
  p019:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: I
    A: ours
    B: paper
  p020:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: IV
    A: ours
    B: paper
  p021:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: III
    A: paper
    B: ours
  p022:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: IV
    A: paper
    B: ours
  p023:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: III
    A: paper
    B: ours
  p024:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: I
    A: ours
    B: paper
  p025:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: IV
    A: paper
    B: ours
  p026:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: I
    A: paper
    B: ours
  p027:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: I
    A: ours
    B: paper
  p028:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: IV
    A: paper
    B: ours
  p029:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: IV
    A: paper
    B: ours
  p030:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: III
    A: ours
    B: paper
  p031:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: II
    A: paper
    B: ours
  p032:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: IV
    A: ours
    B: paper
  p033:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: IV
    A: ours
    B: paper
  p034:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: I
    A: paper
    B: ours
  p035:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: III
    A: paper
    B: ours
  p036:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: II
    A: paper
    B: ours
