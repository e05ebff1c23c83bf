kind: answers
seed: 701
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
    run: exam_week-caleb-no_memory-local-s2
    robot: caleb+no_memory
    seed: 2
    scenario: III
  a002:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: IV
  a003:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: III
  a004:
    run: exam_week-caleb-no_emotion-local-s0
    robot: caleb+no_emotion
    seed: 0
    scenario: II
  a005:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: IV
  a006:
    run: exam_week-caleb-no_memory-local-s1
    robot: caleb+no_memory
    seed: 1
    scenario: I
  a007:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: I
  a008:
    run: exam_week-caleb-no_memory-local-s1
    robot: caleb+no_memory
    seed: 1
    scenario: II
  a009:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: II
  a010:
    run: exam_week-caleb-no_emotion-local-s2
    robot: caleb+no_emotion
    seed: 2
    scenario: IV
  a011:
    run: exam_week-caleb-no_emotion-local-s0
    robot: caleb+no_emotion
    seed: 0
    scenario: IV
  a012:
    run: exam_week-caleb-no_emotion-local-s0
    robot: caleb+no_emotion
    seed: 0
    scenario: I
  a013:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: II
  a014:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: I
  a015:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: IV
  a016:
    run: exam_week-caleb-no_emotion-local-s1
    robot: caleb+no_emotion
    seed: 1
    scenario: I
  a017:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: II
  a018:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: II
  a019:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: III
  a020:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: III
  a021:
    run: exam_week-caleb-no_memory-local-s0
    robot: caleb+no_memory
    seed: 0
    scenario: III
  a022:
    run: exam_week-caleb-none-local-s2
    robot: caleb
    seed: 2
    scenario: III
  a023:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: I
  a024:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: III
  a025:
    run: exam_week-caleb-no_emotion-local-s1
    robot: caleb+no_emotion
    seed: 1
    scenario: IV
  a026:
    run: exam_week-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: IV
  a027:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: III
  a028:
    run: exam_week-caleb-no_emotion-local-s1
    robot: caleb+no_emotion
    seed: 1
    scenario: II
  a029:
    run: exam_week-caleb-no_emotion-local-s2
    robot: caleb+no_emotion
    seed: 2
    scenario: III
  a030:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: III
  a031:
    run: exam_week-caleb-no_memory-local-s2
    robot: caleb+no_memory
    seed: 2
    scenario: IV
  a032:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: III
  a033:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: I
  a034:
    run: exam_week-caleb-no_emotion-local-s2
    robot: caleb+no_emotion
    seed: 2
    scenario: I
  a035:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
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
    scenario: II
  a038:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: IV
  a039:
    run: exam_week-caleb-no_memory-local-s0
    robot: caleb+no_memory
    seed: 0
    scenario: I
  a040:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: I
  a041:
    run: exam_week-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: II
  a042:
    run: exam_week-caleb-no_memory-local-s1
    robot: caleb+no_memory
    seed: 1
    scenario: IV
  a043:
    run: exam_week-caleb-no_emotion-local-s0
    robot: caleb+no_emotion
    seed: 0
    scenario: III
  a044:
    run: exam_week-caleb-no_emotion-local-s1
    robot: caleb+no_emotion
    seed: 1
    scenario: III
  a045:
    run: exam_week-caleb-no_memory-local-s0
    robot: caleb+no_memory
    seed: 0
    scenario: II
  a046:
    run: exam_week-caleb-no_memory-local-s2
    robot: caleb+no_memory
    seed: 2
    scenario: II
  a047:
    run: exam_week-caleb-no_memory-local-s2
    robot: caleb+no_memory
    seed: 2
    scenario: I
  a048:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: II
  a049:
    run: exam_week-bella-none-local-s1
    robot: bella
    seed: 1
    scenario: IV
  a050:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: II
  a051:
    run: exam_week-caleb-none-local-s1
    robot: caleb
    seed: 1
    scenario: I
  a052:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: III
  a053:
    run: exam_week-bella-none-local-s2
    robot: bella
    seed: 2
    scenario: I
  a054:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: I
  a055:
    run: exam_week-caleb-no_memory-local-s1
    robot: caleb+no_memory
    seed: 1
    scenario: III
  a056:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: II
  a057:
    run: exam_week-caleb-no_memory-local-s0
    robot: caleb+no_memory
    seed: 0
    scenario: IV
  a058:
    run: exam_week-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: IV
  a059:
    run: exam_week-adam-none-local-s1
    robot: adam
    seed: 1
    scenario: IV
  a060:
    run: exam_week-adam-none-local-s2
    robot: adam
    seed: 2
    scenario: IV
