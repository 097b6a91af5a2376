#!/usr/bin/env python3
"""Writes a pseudo translation: every source string of a Qt Linguist .ts, each line wrapped in ⟦…⟧.

    scripts/pseudo_translation.py translations/origamic_zh_CN.ts build/.../origamic_pseudo.ts

lrelease then turns the result into a .qm. Under it every string that went through tr() shows its
markers, so a screen or a --help text with an unmarked line has a string that escaped translation (or
one that is not in the .ts yet). Leading blanks stay outside the markers, so help columns keep their
alignment; placeholders (%1, %n, ...) and accelerators (&File) are kept as they are.
"""
import sys
import xml.etree.ElementTree as ET

OPEN, CLOSE = "\u27e6", "\u27e7"


def pseudo(text: str) -> str:
    lines = []
    for line in text.split("\n"):
        body = line.lstrip(" ")
        lines.append(line if not body.strip() else line[: len(line) - len(body)] + OPEN + body + CLOSE)
    return "\n".join(lines)


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    source, target = sys.argv[1], sys.argv[2]
    try:
        tree = ET.parse(source)
    except (OSError, ET.ParseError) as e:
        print(f"pseudo_translation.py: cannot read {source}: {e}", file=sys.stderr)
        return 1
    root = tree.getroot()
    root.set("language", "en_XA")  # the usual code of a pseudo locale
    messages = 0
    for message in root.iter("message"):
        text = message.findtext("source") or ""
        translation = message.find("translation")
        if translation is None:
            translation = ET.SubElement(message, "translation")
        translation.attrib.clear()  # drop "unfinished", "vanished", "obsolete": all are used
        for child in list(translation):
            translation.remove(child)
        if message.get("numerus") == "yes":
            translation.text = None
            for _ in range(2):
                ET.SubElement(translation, "numerusform").text = pseudo(text)
        else:
            translation.text = pseudo(text)
        messages += 1
    if messages == 0:
        print(f"pseudo_translation.py: {source} holds no messages", file=sys.stderr)
        return 1
    tree.write(target, encoding="utf-8", xml_declaration=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
