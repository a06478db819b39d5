#!/usr/bin/python3
"""list_skipped.py JUNIT.xml: prints every test ctest skipped (`ctest
--output-junit`), each with the reason its output gives: a gtest skip's
message (the lines between "...: Skipped" and "[  SKIPPED ]"), a "SKIP:"
line (tests/cli/need_data.sh), or else the output's last line. ctest's own
summary names skipped tests without saying why."""
import sys
import xml.etree.ElementTree as ET


def reason(case):
    lines = [l.rstrip() for l in (case.findtext("system-out") or "").splitlines()]
    for i, l in enumerate(lines):
        if l.endswith(": Skipped"):
            message = []
            for m in lines[i + 1:]:
                if m.startswith("[  SKIPPED ]"):
                    break
                message.append(m.strip())
            if any(message):
                return " ".join(m for m in message if m)
    for l in lines:
        if l.lstrip().startswith("SKIP"):
            return l.strip()
    text = [l.strip() for l in lines if l.strip()]
    if text:
        return text[-1]
    skipped = case.find("skipped")
    return skipped.get("message", "no reason given") if skipped is not None else "no reason given"


skipped = [c for c in ET.parse(sys.argv[1]).getroot().iter("testcase") if c.get("status") == "notrun"]
print(f"{len(skipped)} test{'' if len(skipped) == 1 else 's'} skipped" + (":" if skipped else ""))
for c in skipped:
    print(f"  SKIPPED {c.get('name')}: {reason(c)}")
