kind: answers
seed: 401
runs:
- data/recorded/exam_week-adam-none-local-s0
- data/recorded/exam_week-adam-none-local-s1
- data/recorded/exam_week-adam-none-local-s2
- data/recorded/exam_week-bella-none-local-s0
- data/recorded/exam_week-bella-none-local-s1
- data/recorded/exam_week-bella-none-local-s2
- data/recorded/exam_week-caleb-no_emotion-local-s0
- data/recorded/exam_week-caleb-no_emotion-local-s1
- data/recorded/exam_week-caleb-no_emotion-local-s2
- data/recorded/exam_week-caleb-no_memory-local-s0
- data/recorded/exam_week-caleb-no_memory-local-s1
- data/recorded/exam_week-caleb-no_memory-local-s2
- data/recorded/exam_week-caleb-none-local-s0
- data/recorded/exam_week-caleb-none-local-s1
- data/recorded/exam_week-caleb-none-local-s2
key:
  a001:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: IV
  a002:
    run: exam_week-caleb-no_emotion-local-s0
    robot: caleb+no_emotion
    seed: 0
    scenario: II
  a003:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: I
  a004:
    run: exam_week-caleb-no_memory-local-s2
    robot: caleb+no_memory
    seed: 2
    scenario: IV
  a005:
    run: exam_week-caleb-no_memory-local-s0
    robot: caleb+no_memory
    seed: 0
    scenario: IV
  a006:
    run: exam_week-caleb-no_emotion-local-s1
    robot: caleb+no_emotion
    seed: 1
    scenario: IV
  a007:
    run: exam_week-caleb-no_emotion-local-s1
    robot: caleb+no_emotion
    seed: 1
    scenario: II
  a008:
    run: exam_week-caleb-no_memory-local-s2
    robot: caleb+no_memory
    seed: 2
    scenario: III
  a009:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: II
  a010:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: III
  a011:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: IV
  a012:
    run: exam_week-caleb-no_memory-local-s2
    robot: caleb+no_memory
    seed: 2
    scenario: II
  a013:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: I
  a014:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: III
  a015:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: II
  a016:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: II
  a017:
    run: exam_week-caleb-no_memory-local-s2
    robot: caleb+no_memory
    seed: 2
    scenario: I
  a018:
    run: exam_week-caleb-no_emotion-local-s2
    robot: caleb+no_emotion
    seed: 2
    scenario: IV
  a019:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: III
  a020:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: I
  a021:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: II
  a022:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: I
  a023:
    run: exam_week-caleb-no_memory-local-s1
    robot: caleb+no_memory
    seed: 1
    scenario: IV
  a024:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: II
  a025:
    run: exam_week-caleb-no_memory-local-s1
    robot: caleb+no_memory
    seed: 1
    scenario: I
  a026:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: IV
  a027:
    run: exam_week-caleb-no_emotion-local-s2
    robot: caleb+no_emotion
    seed: 2
    scenario: I
  a028:
    run: exam_week-caleb-no_emotion-local-s2
    robot: caleb+no_emotion
    seed: 2
    scenario: II
  a029:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: IV
  a030:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: III
  a031:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: I
  a032:
    run: exam_week-caleb-no_memory-local-s1
    robot: caleb+no_memory
    seed: 1
    scenario: II
  a033:
    run: exam_week-caleb-no_memory-local-s0
    robot: caleb+no_memory
    seed: 0
    scenario: I
  a034:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: II
  a035:
    run: exam_week-caleb-no_memory-local-s0
    robot: caleb+no_memory
    seed: 0
    scenario: III
  a036:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: III
  a037:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: I
  a038:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: III
  a039:
    run: exam_week-caleb-no_memory-local-s0
    robot: caleb+no_memory
    seed: 0
    scenario: II
  a040:
    run: exam_week-caleb-no_emotion-local-s0
    robot: caleb+no_emotion
    seed: 0
    scenario: III
  a041:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: III
  a042:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: I
  a043:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: II
  a044:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: III
  a045:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: IV
  a046:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: IV
  a047:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: I
  a048:
    run: exam_week-caleb-no_emotion-local-s1
    robot: caleb+no_emotion
    seed: 1
    scenario: I
  a049:
    run: exam_week-caleb-no_emotion-local-s0
    robot: caleb+no_emotion
    seed: 0
    scenario: I
  a050:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: II
  a051:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: II
  a052:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: IV
  a053:
    run: exam_week-caleb-no_emotion-local-s0
    robot: caleb+no_emotion
    seed: 0
    scenario: IV
  a054:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: I
  a055:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: IV
  a056:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: IV
  a057:
    run: exam_week-caleb-no_memory-local-s1
    robot: caleb+no_memory
    seed: 1
    scenario: III
  a058:
    run: exam_week-caleb-no_emotion-local-s1
    robot: caleb+no_emotion
    seed: 1
    scenario: III
  a059:
    run: exam_week-caleb-no_emotion-local-s2
    robot: caleb+no_emotion
    seed: 2
    scenario: III
  a060:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: III
