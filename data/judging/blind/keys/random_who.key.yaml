kind: who
seed: 301
runs:
- runs/random/exam_week-r01-none-local-s0
- runs/random/exam_week-r02-none-local-s0
- runs/random/exam_week-r03-none-local-s0
- runs/random/exam_week-r04-none-local-s0
- runs/random/exam_week-r05-none-local-s0
- runs/random/exam_week-r06-none-local-s0
- runs/random/exam_week-r07-none-local-s0
- runs/random/exam_week-r08-none-local-s0
- runs/random/exam_week-r09-none-local-s0
- runs/random/exam_week-r10-none-local-s0
- runs/random/night_shift-r01-none-local-s0
- runs/random/night_shift-r02-none-local-s0
- runs/random/night_shift-r03-none-local-s0
- runs/random/night_shift-r04-none-local-s0
- runs/random/night_shift-r05-none-local-s0
- runs/random/night_shift-r06-none-local-s0
- runs/random/night_shift-r07-none-local-s0
- runs/random/night_shift-r08-none-local-s0
- runs/random/night_shift-r09-none-local-s0
- runs/random/night_shift-r10-none-local-s0
key:
  w001:
    run: night_shift-r09-none-local-s0
    robot: r09
    seed: 0
    scenario: hungry
  w002:
    run: exam_week-r02-none-local-s0
    robot: r02
    seed: 0
    scenario: IV
  w003:
    run: night_shift-r08-none-local-s0
    robot: r08
    seed: 0
    scenario: relief
  w004:
    run: exam_week-r07-none-local-s0
    robot: r07
    seed: 0
    scenario: III
  w005:
    run: night_shift-r06-none-local-s0
    robot: r06
    seed: 0
    scenario: milk
  w006:
    run: exam_week-r04-none-local-s0
    robot: r04
    seed: 0
    scenario: II
  w007:
    run: night_shift-r02-none-local-s0
    robot: r02
    seed: 0
    scenario: home
  w008:
    run: night_shift-r03-none-local-s0
    robot: r03
    seed: 0
    scenario: leaving
  w009:
    run: night_shift-r08-none-local-s0
    robot: r08
    seed: 0
    scenario: milk
  w010:
    run: night_shift-r08-none-local-s0
    robot: r08
    seed: 0
    scenario: home
  w011:
    run: night_shift-r04-none-local-s0
    robot: r04
    seed: 0
    scenario: leaving
  w012:
    run: night_shift-r03-none-local-s0
    robot: r03
    seed: 0
    scenario: milk
  w013:
    run: exam_week-r05-none-local-s0
    robot: r05
    seed: 0
    scenario: IV
  w014:
    run: night_shift-r08-none-local-s0
    robot: r08
    seed: 0
    scenario: leaving
  w015:
    run: night_shift-r09-none-local-s0
    robot: r09
    seed: 0
    scenario: leaving
  w016:
    run: exam_week-r08-none-local-s0
    robot: r08
    seed: 0
    scenario: IV
  w017:
    run: night_shift-r01-none-local-s0
    robot: r01
    seed: 0
    scenario: home
  w018:
    run: exam_week-r05-none-local-s0
    robot: r05
    seed: 0
    scenario: I
  w019:
    run: night_shift-r10-none-local-s0
    robot: r10
    seed: 0
    scenario: leaving
  w020:
    run: exam_week-r03-none-local-s0
    robot: r03
    seed: 0
    scenario: II
  w021:
    run: night_shift-r05-none-local-s0
    robot: r05
    seed: 0
    scenario: milk
  w022:
    run: night_shift-r02-none-local-s0
    robot: r02
    seed: 0
    scenario: milk
  w023:
    run: night_shift-r09-none-local-s0
    robot: r09
    seed: 0
    scenario: milk
  w024:
    run: exam_week-r07-none-local-s0
    robot: r07
    seed: 0
    scenario: II
  w025:
    run: exam_week-r02-none-local-s0
    robot: r02
    seed: 0
    scenario: III
  w026:
    run: exam_week-r05-none-local-s0
    robot: r05
    seed: 0
    scenario: II
  w027:
    run: night_shift-r02-none-local-s0
    robot: r02
    seed: 0
    scenario: relief
  w028:
    run: exam_week-r08-none-local-s0
    robot: r08
    seed: 0
    scenario: II
  w029:
    run: night_shift-r03-none-local-s0
    robot: r03
    seed: 0
    scenario: relief
  w030:
    run: exam_week-r08-none-local-s0
    robot: r08
    seed: 0
    scenario: I
  w031:
    run: night_shift-r07-none-local-s0
    robot: r07
    seed: 0
    scenario: hungry
  w032:
    run: night_shift-r06-none-local-s0
    robot: r06
    seed: 0
    scenario: relief
  w033:
    run: night_shift-r05-none-local-s0
    robot: r05
    seed: 0
    scenario: relief
  w034:
    run: night_shift-r02-none-local-s0
    robot: r02
    seed: 0
    scenario: leaving
  w035:
    run: night_shift-r05-none-local-s0
    robot: r05
    seed: 0
    scenario: leaving
  w036:
    run: exam_week-r10-none-local-s0
    robot: r10
    seed: 0
    scenario: II
  w037:
    run: exam_week-r09-none-local-s0
    robot: r09
    seed: 0
    scenario: I
  w038:
    run: exam_week-r07-none-local-s0
    robot: r07
    seed: 0
    scenario: I
  w039:
    run: exam_week-r09-none-local-s0
    robot: r09
    seed: 0
    scenario: II
  w040:
    run: night_shift-r04-none-local-s0
    robot: r04
    seed: 0
    scenario: hungry
  w041:
    run: night_shift-r01-none-local-s0
    robot: r01
    seed: 0
    scenario: milk
  w042:
    run: exam_week-r10-none-local-s0
    robot: r10
    seed: 0
    scenario: I
  w043:
    run: night_shift-r10-none-local-s0
    robot: r10
    seed: 0
    scenario: relief
  w044:
    run: exam_week-r04-none-local-s0
    robot: r04
    seed: 0
    scenario: IV
  w045:
    run: exam_week-r09-none-local-s0
    robot: r09
    seed: 0
    scenario: III
  w046:
    run: night_shift-r01-none-local-s0
    robot: r01
    seed: 0
    scenario: leaving
  w047:
    run: night_shift-r10-none-local-s0
    robot: r10
    seed: 0
    scenario: milk
  w048:
    run: exam_week-r01-none-local-s0
    robot: r01
    seed: 0
    scenario: III
  w049:
    run: exam_week-r01-none-local-s0
    robot: r01
    seed: 0
    scenario: IV
  w050:
    run: exam_week-r10-none-local-s0
    robot: r10
    seed: 0
    scenario: IV
  w051:
    run: exam_week-r06-none-local-s0
    robot: r06
    seed: 0
    scenario: II
  w052:
    run: exam_week-r03-none-local-s0
    robot: r03
    seed: 0
    scenario: III
  w053:
    run: night_shift-r02-none-local-s0
    robot: r02
    seed: 0
    scenario: hungry
  w054:
    run: exam_week-r02-none-local-s0
    robot: r02
    seed: 0
    scenario: II
  w055:
    run: night_shift-r09-none-local-s0
    robot: r09
    seed: 0
    scenario: relief
  w056:
    run: night_shift-r05-none-local-s0
    robot: r05
    seed: 0
    scenario: home
  w057:
    run: exam_week-r01-none-local-s0
    robot: r01
    seed: 0
    scenario: II
  w058:
    run: night_shift-r09-none-local-s0
    robot: r09
    seed: 0
    scenario: home
  w059:
    run: exam_week-r06-none-local-s0
    robot: r06
    seed: 0
    scenario: I
  w060:
    run: night_shift-r06-none-local-s0
    robot: r06
    seed: 0
    scenario: leaving
  w061:
    run: exam_week-r04-none-local-s0
    robot: r04
    seed: 0
    scenario: I
  w062:
    run: night_shift-r10-none-local-s0
    robot: r10
    seed: 0
    scenario: home
  w063:
    run: night_shift-r07-none-local-s0
    robot: r07
    seed: 0
    scenario: milk
  w064:
    run: exam_week-r07-none-local-s0
    robot: r07
    seed: 0
    scenario: IV
  w065:
    run: night_shift-r07-none-local-s0
    robot: r07
    seed: 0
    scenario: relief
  w066:
    run: night_shift-r06-none-local-s0
    robot: r06
    seed: 0
    scenario: home
  w067:
    run: night_shift-r05-none-local-s0
    robot: r05
    seed: 0
    scenario: hungry
  w068:
    run: exam_week-r10-none-local-s0
    robot: r10
    seed: 0
    scenario: III
  w069:
    run: exam_week-r03-none-local-s0
    robot: r03
    seed: 0
    scenario: I
  w070:
    run: exam_week-r06-none-local-s0
    robot: r06
    seed: 0
    scenario: III
  w071:
    run: night_shift-r10-none-local-s0
    robot: r10
    seed: 0
    scenario: hungry
  w072:
    run: night_shift-r01-none-local-s0
    robot: r01
    seed: 0
    scenario: relief
  w073:
    run: exam_week-r06-none-local-s0
    robot: r06
    seed: 0
    scenario: IV
  w074:
    run: night_shift-r04-none-local-s0
    robot: r04
    seed: 0
    scenario: milk
  w075:
    run: exam_week-r01-none-local-s0
    robot: r01
    seed: 0
    scenario: I
  w076:
    run: exam_week-r02-none-local-s0
    robot: r02
    seed: 0
    scenario: I
  w077:
    run: night_shift-r07-none-local-s0
    robot: r07
    seed: 0
    scenario: leaving
  w078:
    run: night_shift-r01-none-local-s0
    robot: r01
    seed: 0
    scenario: hungry
  w079:
    run: night_shift-r04-none-local-s0
    robot: r04
    seed: 0
    scenario: relief
  w080:
    run: night_shift-r08-none-local-s0
    robot: r08
    seed: 0
    scenario: hungry
  w081:
    run: exam_week-r04-none-local-s0
    robot: r04
    seed: 0
    scenario: III
  w082:
    run: night_shift-r03-none-local-s0
    robot: r03
    seed: 0
    scenario: home
  w083:
    run: exam_week-r05-none-local-s0
    robot: r05
    seed: 0
    scenario: III
  w084:
    run: exam_week-r03-none-local-s0
    robot: r03
    seed: 0
    scenario: IV
  w085:
    run: night_shift-r06-none-local-s0
    robot: r06
    seed: 0
    scenario: hungry
  w086:
    run: night_shift-r07-none-local-s0
    robot: r07
    seed: 0
    scenario: home
  w087:
    run: night_shift-r03-none-local-s0
    robot: r03
    seed: 0
    scenario: hungry
  w088:
    run: exam_week-r08-none-local-s0
    robot: r08
    seed: 0
    scenario: III
  w089:
    run: exam_week-r09-none-local-s0
    robot: r09
    seed: 0
    scenario: IV
  w090:
    run: night_shift-r04-none-local-s0
    robot: r04
    seed: 0
    scenario: home
