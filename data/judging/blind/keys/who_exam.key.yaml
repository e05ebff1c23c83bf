kind: who
seed: 103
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
  w001:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: II
  w002:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: III
  w003:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: II
  w004:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: II
  w005:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: III
  w006:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: I
  w007:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: I
  w008:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: IV
  w009:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: IV
  w010:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: IV
  w011:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: IV
  w012:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: II
  w013:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: III
  w014:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: I
  w015:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: III
  w016:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: I
  w017:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: I
  w018:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: II
  w019:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: I
  w020:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: III
  w021:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: II
  w022:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: III
  w023:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: I
  w024:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: IV
  w025:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: IV
  w026:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: I
  w027:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: III
  w028:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: II
  w029:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: IV
  w030:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: I
  w031:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: II
  w032:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: IV
  w033:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: III
  w034:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: IV
  w035:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: III
  w036:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: II
