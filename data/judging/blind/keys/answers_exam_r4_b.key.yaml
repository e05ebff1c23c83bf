kind: answers
seed: 702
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
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: IV
  a002:
    run: exam_week-caleb-no_memory-local-s1
    robot: caleb+no_memory
    seed: 1
    scenario: II
  a003:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: II
  a004:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: II
  a005:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: I
  a006:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: IV
  a007:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: I
  a008:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: I
  a009:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: I
  a010:
    run: exam_week-caleb-no_emotion-local-s1
    robot: caleb+no_emotion
    seed: 1
    scenario: III
  a011:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: I
  a012:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: III
  a013:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: III
  a014:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: I
  a015:
    run: exam_week-caleb-no_memory-local-s0
    robot: caleb+no_memory
    seed: 0
    scenario: II
  a016:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: I
  a017:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: IV
  a018:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: IV
  a019:
    run: exam_week-caleb-no_memory-local-s1
    robot: caleb+no_memory
    seed: 1
    scenario: IV
  a020:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: III
  a021:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: IV
  a022:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: II
  a023:
    run: exam_week-caleb-no_emotion-local-s2
    robot: caleb+no_emotion
    seed: 2
    scenario: I
  a024:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: I
  a025:
    run: exam_week-caleb-no_emotion-local-s0
    robot: caleb+no_emotion
    seed: 0
    scenario: I
  a026:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: III
  a027:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: II
  a028:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: III
  a029:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: IV
  a030:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: IV
  a031:
    run: exam_week-caleb-no_emotion-local-s0
    robot: caleb+no_emotion
    seed: 0
    scenario: III
  a032:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: IV
  a033:
    run: exam_week-caleb-no_memory-local-s0
    robot: caleb+no_memory
    seed: 0
    scenario: I
  a034:
    run: exam_week-caleb-no_emotion-local-s2
    robot: caleb+no_emotion
    seed: 2
    scenario: II
  a035:
    run: exam_week-caleb-no_emotion-local-s1
    robot: caleb+no_emotion
    seed: 1
    scenario: I
  a036:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: II
  a037:
    run: exam_week-caleb-no_emotion-local-s2
    robot: caleb+no_emotion
    seed: 2
    scenario: IV
  a038:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: II
  a039:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: III
  a040:
    run: exam_week-caleb-no_memory-local-s0
    robot: caleb+no_memory
    seed: 0
    scenario: III
  a041:
    run: exam_week-caleb-no_emotion-local-s1
    robot: caleb+no_emotion
    seed: 1
    scenario: IV
  a042:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: IV
  a043:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: III
  a044:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: II
  a045:
    run: exam_week-caleb-no_memory-local-s1
    robot: caleb+no_memory
    seed: 1
    scenario: I
  a046:
    run: exam_week-caleb-no_emotion-local-s0
    robot: caleb+no_emotion
    seed: 0
    scenario: II
  a047:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: III
  a048:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: I
  a049:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: II
  a050:
    run: exam_week-caleb-no_memory-local-s0
    robot: caleb+no_memory
    seed: 0
    scenario: IV
  a051:
    run: exam_week-caleb-no_emotion-local-s0
    robot: caleb+no_emotion
    seed: 0
    scenario: IV
  a052:
    run: exam_week-caleb-no_memory-local-s1
    robot: caleb+no_memory
    seed: 1
    scenario: III
  a053:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: II
  a054:
    run: exam_week-caleb-no_emotion-local-s1
    robot: caleb+no_emotion
    seed: 1
    scenario: II
  a055:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: III
  a056:
    run: exam_week-caleb-no_memory-local-s2
    robot: caleb+no_memory
    seed: 2
    scenario: I
  a057:
    run: exam_week-caleb-no_memory-local-s2
    robot: caleb+no_memory
    seed: 2
    scenario: II
  a058:
    run: exam_week-caleb-no_emotion-local-s2
    robot: caleb+no_emotion
    seed: 2
    scenario: III
  a059:
    run: exam_week-caleb-no_memory-local-s2
    robot: caleb+no_memory
    seed: 2
    scenario: IV
  a060:
    run: exam_week-caleb-no_memory-local-s2
    robot: caleb+no_memory
    seed: 2
    scenario: III
