kind: who
seed: 704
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
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: I
  w002:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: II
  w003:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: II
  w004:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: III
  w005:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: III
  w006:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: II
  w007:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: III
  w008:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: II
  w009:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: III
  w010:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: IV
  w011:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: III
  w012:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: I
  w013:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: IV
  w014:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: I
  w015:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: IV
  w016:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: III
  w017:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: II
  w018:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: I
  w019:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: IV
  w020:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: II
  w021:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: III
  w022:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: IV
  w023:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: IV
  w024:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: IV
  w025:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: I
  w026:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: III
  w027:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: IV
  w028:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: II
  w029:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: II
  w030:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: IV
  w031:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: III
  w032:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: I
  w033:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: I
  w034:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: I
  w035:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: II
  w036:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: I
