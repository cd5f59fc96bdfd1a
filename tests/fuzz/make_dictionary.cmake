# Writes a libFuzzer dictionary (-dict) of the element and attribute names of the given XSDs, as tags and
# attribute starts, plus the units of helix's unit table: cmake -DOUT=f.dict -DXSDS="a.xsd;b.xsd" -P this.
set(entries "")
foreach(xsd ${XSDS})
  file(STRINGS ${xsd} lines REGEX "name=\"[A-Za-z_][A-Za-z0-9_]*\"")
  foreach(line ${lines})
    string(REGEX MATCH "name=\"([A-Za-z_][A-Za-z0-9_]*)\"" _ "${line}")
    list(APPEND entries "\"<${CMAKE_MATCH_1}\"" "\"</${CMAKE_MATCH_1}>\"" "\" ${CMAKE_MATCH_1}=\\\"\"")
  endforeach()
endforeach()
foreach(word "unit=\\\"" "\\\"-\\\"" "m" "ft" "kg" "deg" "rad" "rad/sec" "kg-m^2" "1/rad" "m^2" "s" "Hz" "1e-320" "1e308"
        "-0" "nan" "inf" "&#" "<!DOCTYPE" "<!ENTITY" "$(arg " "$(env " "$(dirname)" "$(repo)" "$(bindir)" "==" "!=")
  list(APPEND entries "\"${word}\"")
endforeach()
list(REMOVE_DUPLICATES entries)
list(JOIN entries "\n" text)
file(WRITE ${OUT} "${text}\n")
