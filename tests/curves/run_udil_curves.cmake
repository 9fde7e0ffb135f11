# Runs udil-curves (PROGRAM) on the CSV files in DATA, writing into OUT, and checks its outputs.
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})

execute_process(
  COMMAND ${PROGRAM} --series UDIL=${DATA}/udil_s0.csv,${DATA}/udil_s1.csv,${DATA}/udil_s2.csv
          --series GWIL=${DATA}/gwil_s0.csv,${DATA}/gwil_s1.csv
          --title "smoke test" --x-label "env steps" --y-label "score"
          --png ${OUT}/curves.png --markdown ${OUT}/table.md
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "udil-curves failed (${rc}):\n${out}\n${err}")
endif()

# The PNG: present, non-trivial, with the 8-byte PNG signature.
file(SIZE ${OUT}/curves.png png_size)
if(png_size LESS 1000)
  message(FATAL_ERROR "curves.png has only ${png_size} bytes")
endif()
file(READ ${OUT}/curves.png signature LIMIT 8 HEX)
if(NOT signature STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "curves.png does not start with the PNG signature: ${signature}")
endif()

# The table: UDIL's final point over three seeds (0.6, 0.8, 0.7: s.e. 0.1 / sqrt(3) = 0.0577);
# GWIL's runs share only 1000 and 2000 steps (0.10, 0.15).
set(expected "| series | runs | final env steps | final mean +- s.e. | per-seed finals |
|---|---|---|---|---|
| UDIL | 3 | 3000 | 0.700 +- 0.058 | 0.600 / 0.800 / 0.700 |
| GWIL | 2 | 2000 | 0.125 +- 0.025 | 0.100 / 0.150 |
")
file(READ ${OUT}/table.md table)
if(NOT table STREQUAL expected)
  message(FATAL_ERROR "table.md:\n${table}\nexpected:\n${expected}")
endif()
string(FIND "${out}" "${expected}" at)
if(at LESS 0)
  message(FATAL_ERROR "the table is not on standard output:\n${out}")
endif()
string(FIND "${err}" "series GWIL: the runs disagree on their evaluation steps; using the 2 steps all 2 runs have, leaving out evaluations of: ${DATA}/gwil_s1.csv (1)" at)
if(at LESS 0)
  message(FATAL_ERROR "no warning about GWIL's mismatched steps:\n${err}")
endif()

# A malformed file: exit code 1 and a message naming the file, line and column.
execute_process(
  COMMAND ${PROGRAM} --series BAD=${DATA}/udil_s0.csv,${DATA}/broken.csv
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${err}" "udil-curves: ${DATA}/broken.csv: line 3, column 2 (score_mean): 'oops' is not a number" at)
if(NOT rc EQUAL 1 OR at LESS 0)
  message(FATAL_ERROR "broken.csv: expected exit code 1 and a located error, got ${rc}:\n${err}")
endif()
