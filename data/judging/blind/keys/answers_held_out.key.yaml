kind: answers
seed: 501
runs:
- data/judging/blind/held_out/runs/h1_tomasz_widower-adam-none-local-s0
- data/judging/blind/held_out/runs/h1_tomasz_widower-bella-none-local-s0
- data/judging/blind/held_out/runs/h1_tomasz_widower-caleb-none-local-s0
- data/judging/blind/held_out/runs/h2_daniel_new_dad-adam-none-local-s0
- data/judging/blind/held_out/runs/h2_daniel_new_dad-bella-none-local-s0
- data/judging/blind/held_out/runs/h2_daniel_new_dad-caleb-none-local-s0
- data/judging/blind/held_out/runs/h3_hiroshi_heart-adam-none-local-s0
- data/judging/blind/held_out/runs/h3_hiroshi_heart-bella-none-local-s0
- data/judging/blind/held_out/runs/h3_hiroshi_heart-caleb-none-local-s0
- data/judging/blind/held_out/runs/h4_rosa_new_hip-adam-none-local-s0
- data/judging/blind/held_out/runs/h4_rosa_new_hip-bella-none-local-s0
- data/judging/blind/held_out/runs/h4_rosa_new_hip-caleb-none-local-s0
- data/judging/blind/held_out/runs/h5_farah_times_tables-adam-none-local-s0
- data/judging/blind/held_out/runs/h5_farah_times_tables-bella-none-local-s0
- data/judging/blind/held_out/runs/h5_farah_times_tables-caleb-none-local-s0
- data/judging/blind/held_out/runs/h6_ingrid_italian-adam-none-local-s0
- data/judging/blind/held_out/runs/h6_ingrid_italian-bella-none-local-s0
- data/judging/blind/held_out/runs/h6_ingrid_italian-caleb-none-local-s0
key:
  a001:
    run: h5_farah_times_tables-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T5
  a002:
    run: h5_farah_times_tables-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T1
  a003:
    run: h6_ingrid_italian-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T1
  a004:
    run: h6_ingrid_italian-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T5
  a005:
    run: h4_rosa_new_hip-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T3
  a006:
    run: h3_hiroshi_heart-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T1
  a007:
    run: h3_hiroshi_heart-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T4
  a008:
    run: h5_farah_times_tables-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T4
  a009:
    run: h5_farah_times_tables-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T5
  a010:
    run: h1_tomasz_widower-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T4
  a011:
    run: h1_tomasz_widower-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T5
  a012:
    run: h6_ingrid_italian-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T3
  a013:
    run: h1_tomasz_widower-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T4
  a014:
    run: h5_farah_times_tables-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T5
  a015:
    run: h2_daniel_new_dad-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T5
  a016:
    run: h4_rosa_new_hip-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T4
  a017:
    run: h3_hiroshi_heart-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T3
  a018:
    run: h2_daniel_new_dad-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T3
  a019:
    run: h2_daniel_new_dad-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T5
  a020:
    run: h6_ingrid_italian-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T3
  a021:
    run: h5_farah_times_tables-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T1
  a022:
    run: h4_rosa_new_hip-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T5
  a023:
    run: h1_tomasz_widower-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T1
  a024:
    run: h1_tomasz_widower-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T3
  a025:
    run: h6_ingrid_italian-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T3
  a026:
    run: h2_daniel_new_dad-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T2
  a027:
    run: h5_farah_times_tables-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T1
  a028:
    run: h4_rosa_new_hip-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T1
  a029:
    run: h6_ingrid_italian-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T1
  a030:
    run: h1_tomasz_widower-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T2
  a031:
    run: h3_hiroshi_heart-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T2
  a032:
    run: h1_tomasz_widower-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T2
  a033:
    run: h5_farah_times_tables-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T2
  a034:
    run: h2_daniel_new_dad-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T4
  a035:
    run: h6_ingrid_italian-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T4
  a036:
    run: h3_hiroshi_heart-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T3
  a037:
    run: h2_daniel_new_dad-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T2
  a038:
    run: h3_hiroshi_heart-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T1
  a039:
    run: h3_hiroshi_heart-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T5
  a040:
    run: h6_ingrid_italian-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T2
  a041:
    run: h1_tomasz_widower-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T4
  a042:
    run: h6_ingrid_italian-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T4
  a043:
    run: h4_rosa_new_hip-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T3
  a044:
    run: h2_daniel_new_dad-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T4
  a045:
    run: h4_rosa_new_hip-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T2
  a046:
    run: h1_tomasz_widower-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T2
  a047:
    run: h6_ingrid_italian-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T4
  a048:
    run: h5_farah_times_tables-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T4
  a049:
    run: h1_tomasz_widower-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T1
  a050:
    run: h2_daniel_new_dad-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T4
  a051:
    run: h2_daniel_new_dad-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T3
  a052:
    run: h5_farah_times_tables-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T3
  a053:
    run: h4_rosa_new_hip-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T4
  a054:
    run: h3_hiroshi_heart-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T5
  a055:
    run: h6_ingrid_italian-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T1
  a056:
    run: h4_rosa_new_hip-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T1
  a057:
    run: h4_rosa_new_hip-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T2
  a058:
    run: h1_tomasz_widower-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T5
  a059:
    run: h5_farah_times_tables-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T2
  a060:
    run: h4_rosa_new_hip-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T5
  a061:
    run: h6_ingrid_italian-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T2
  a062:
    run: h4_rosa_new_hip-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T4
  a063:
    run: h3_hiroshi_heart-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T2
  a064:
    run: h2_daniel_new_dad-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T3
  a065:
    run: h4_rosa_new_hip-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T5
  a066:
    run: h1_tomasz_widower-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T1
  a067:
    run: h6_ingrid_italian-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T5
  a068:
    run: h3_hiroshi_heart-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T3
  a069:
    run: h6_ingrid_italian-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T2
  a070:
    run: h3_hiroshi_heart-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T5
  a071:
    run: h6_ingrid_italian-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T5
  a072:
    run: h4_rosa_new_hip-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T2
  a073:
    run: h1_tomasz_widower-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T3
  a074:
    run: h4_rosa_new_hip-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T1
  a075:
    run: h2_daniel_new_dad-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T5
  a076:
    run: h5_farah_times_tables-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T2
  a077:
    run: h2_daniel_new_dad-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T1
  a078:
    run: h2_daniel_new_dad-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T2
  a079:
    run: h1_tomasz_widower-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T5
  a080:
    run: h2_daniel_new_dad-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T1
  a081:
    run: h3_hiroshi_heart-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T1
  a082:
    run: h4_rosa_new_hip-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T3
  a083:
    run: h2_daniel_new_dad-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T1
  a084:
    run: h3_hiroshi_heart-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T2
  a085:
    run: h3_hiroshi_heart-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: T4
  a086:
    run: h1_tomasz_widower-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T3
  a087:
    run: h3_hiroshi_heart-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T4
  a088:
    run: h5_farah_times_tables-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T4
  a089:
    run: h5_farah_times_tables-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: T3
  a090:
    run: h5_farah_times_tables-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: T3
