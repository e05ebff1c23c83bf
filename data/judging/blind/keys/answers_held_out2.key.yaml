kind: answers
seed: 705
runs:
- data/judging/blind/held_out2/runs/k1_cellist_lisbon-adam-none-local-s0
- data/judging/blind/held_out2/runs/k1_cellist_lisbon-bella-none-local-s0
- data/judging/blind/held_out2/runs/k1_cellist_lisbon-caleb-none-local-s0
- data/judging/blind/held_out2/runs/k2_teen_melbourne-adam-none-local-s0
- data/judging/blind/held_out2/runs/k2_teen_melbourne-bella-none-local-s0
- data/judging/blind/held_out2/runs/k2_teen_melbourne-caleb-none-local-s0
- data/judging/blind/held_out2/runs/k3_olga_tallinn-adam-none-local-s0
- data/judging/blind/held_out2/runs/k3_olga_tallinn-bella-none-local-s0
- data/judging/blind/held_out2/runs/k3_olga_tallinn-caleb-none-local-s0
- data/judging/blind/held_out2/runs/k4_kenji_sapporo-adam-none-local-s0
- data/judging/blind/held_out2/runs/k4_kenji_sapporo-bella-none-local-s0
- data/judging/blind/held_out2/runs/k4_kenji_sapporo-caleb-none-local-s0
- data/judging/blind/held_out2/runs/k5_zanele_soweto-adam-none-local-s0
- data/judging/blind/held_out2/runs/k5_zanele_soweto-bella-none-local-s0
- data/judging/blind/held_out2/runs/k5_zanele_soweto-caleb-none-local-s0
- data/judging/blind/held_out2/runs/k6_long_calgary-adam-none-local-s0
- data/judging/blind/held_out2/runs/k6_long_calgary-bella-none-local-s0
- data/judging/blind/held_out2/runs/k6_long_calgary-caleb-none-local-s0
key:
  a001:
    run: k6_long_calgary-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: III
  a002:
    run: k4_kenji_sapporo-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: II
  a003:
    run: k5_zanele_soweto-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: IV
  a004:
    run: k1_cellist_lisbon-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: III
  a005:
    run: k5_zanele_soweto-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: IV
  a006:
    run: k1_cellist_lisbon-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: I
  a007:
    run: k2_teen_melbourne-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: III
  a008:
    run: k1_cellist_lisbon-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: III
  a009:
    run: k5_zanele_soweto-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: I
  a010:
    run: k3_olga_tallinn-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: I
  a011:
    run: k6_long_calgary-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: III
  a012:
    run: k3_olga_tallinn-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: III
  a013:
    run: k5_zanele_soweto-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: V
  a014:
    run: k2_teen_melbourne-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: II
  a015:
    run: k2_teen_melbourne-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: I
  a016:
    run: k2_teen_melbourne-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: IV
  a017:
    run: k1_cellist_lisbon-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: II
  a018:
    run: k2_teen_melbourne-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: I
  a019:
    run: k6_long_calgary-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: IV
  a020:
    run: k2_teen_melbourne-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: II
  a021:
    run: k1_cellist_lisbon-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: IV
  a022:
    run: k1_cellist_lisbon-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: I
  a023:
    run: k1_cellist_lisbon-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: V
  a024:
    run: k3_olga_tallinn-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: II
  a025:
    run: k4_kenji_sapporo-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: IV
  a026:
    run: k4_kenji_sapporo-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: V
  a027:
    run: k1_cellist_lisbon-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: III
  a028:
    run: k6_long_calgary-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: IV
  a029:
    run: k6_long_calgary-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: II
  a030:
    run: k3_olga_tallinn-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: V
  a031:
    run: k5_zanele_soweto-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: V
  a032:
    run: k3_olga_tallinn-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: IV
  a033:
    run: k3_olga_tallinn-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: III
  a034:
    run: k4_kenji_sapporo-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: III
  a035:
    run: k6_long_calgary-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: II
  a036:
    run: k4_kenji_sapporo-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: IV
  a037:
    run: k4_kenji_sapporo-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: I
  a038:
    run: k2_teen_melbourne-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: IV
  a039:
    run: k5_zanele_soweto-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: III
  a040:
    run: k2_teen_melbourne-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: IV
  a041:
    run: k3_olga_tallinn-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: II
  a042:
    run: k1_cellist_lisbon-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: I
  a043:
    run: k4_kenji_sapporo-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: I
  a044:
    run: k6_long_calgary-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: III
  a045:
    run: k4_kenji_sapporo-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: III
  a046:
    run: k1_cellist_lisbon-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: V
  a047:
    run: k2_teen_melbourne-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: I
  a048:
    run: k4_kenji_sapporo-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: V
  a049:
    run: k3_olga_tallinn-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: II
  a050:
    run: k2_teen_melbourne-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: III
  a051:
    run: k6_long_calgary-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: I
  a052:
    run: k4_kenji_sapporo-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: V
  a053:
    run: k6_long_calgary-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: V
  a054:
    run: k3_olga_tallinn-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: I
  a055:
    run: k3_olga_tallinn-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: III
  a056:
    run: k5_zanele_soweto-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: III
  a057:
    run: k3_olga_tallinn-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: IV
  a058:
    run: k4_kenji_sapporo-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: IV
  a059:
    run: k5_zanele_soweto-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: II
  a060:
    run: k3_olga_tallinn-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: IV
  a061:
    run: k6_long_calgary-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: II
  a062:
    run: k6_long_calgary-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: V
  a063:
    run: k2_teen_melbourne-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: III
  a064:
    run: k4_kenji_sapporo-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: III
  a065:
    run: k2_teen_melbourne-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: II
  a066:
    run: k5_zanele_soweto-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: IV
  a067:
    run: k3_olga_tallinn-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: V
  a068:
    run: k1_cellist_lisbon-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: II
  a069:
    run: k5_zanele_soweto-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: II
  a070:
    run: k5_zanele_soweto-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: V
  a071:
    run: k5_zanele_soweto-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: III
  a072:
    run: k6_long_calgary-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: I
  a073:
    run: k3_olga_tallinn-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: V
  a074:
    run: k6_long_calgary-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: I
  a075:
    run: k1_cellist_lisbon-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: IV
  a076:
    run: k3_olga_tallinn-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: I
  a077:
    run: k1_cellist_lisbon-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: V
  a078:
    run: k4_kenji_sapporo-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: I
  a079:
    run: k5_zanele_soweto-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: I
  a080:
    run: k5_zanele_soweto-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: II
  a081:
    run: k1_cellist_lisbon-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: IV
  a082:
    run: k5_zanele_soweto-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: I
  a083:
    run: k1_cellist_lisbon-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: II
  a084:
    run: k4_kenji_sapporo-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: II
  a085:
    run: k4_kenji_sapporo-bella-none-local-s0
    robot: bella
    seed: 0
    scenario: II
  a086:
    run: k6_long_calgary-adam-none-local-s0
    robot: adam
    seed: 0
    scenario: IV
  a087:
    run: k6_long_calgary-caleb-none-local-s0
    robot: caleb
    seed: 0
    scenario: V
