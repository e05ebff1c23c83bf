kind: who
seed: 403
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
    scenario: IV
  w002:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: I
  w003:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: III
  w004:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: I
  w005:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: IV
  w006:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: III
  w007:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: III
  w008:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: II
  w009:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: II
  w010:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: I
  w011:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: II
  w012:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: IV
  w013:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: IV
  w014:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: I
  w015:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: I
  w016:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: III
  w017:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: III
  w018:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: IV
  w019:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: II
  w020:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: III
  w021:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: I
  w022:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: III
  w023:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: II
  w024:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: IV
  w025:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: II
  w026:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: III
  w027:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: III
  w028:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: II
  w029:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: IV
  w030:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: II
  w031:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: I
  w032:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: I
  w033:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: II
  w034:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: IV
  w035:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: IV
  w036:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: I
