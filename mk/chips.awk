# chips.awk: fields of boards/chips.h for make (mk/avr.mk).
#   awk -v chip=NAME -v field=N -f mk/chips.awk boards/chips.h   field N (1 = name) of chip NAME's row
#   awk -v field=1 -f mk/chips.awk boards/chips.h                 field N of every row
/^AVR_CHIP\(/ {
    s = $0
    sub(/^AVR_CHIP\(/, "", s)
    sub(/\)[ \t]*$/, "", s)
    n = split(s, a, /[ \t]*,[ \t]*/)
    gsub(/^[ \t]+|[ \t]+$/, "", a[1])
    if (chip != "" && a[1] != chip)
        next
    v = a[field]
    gsub(/^[ \t]*"|"[ \t]*$/, "", v)
    out = out (out == "" ? "" : " ") v
}
END { print out }
