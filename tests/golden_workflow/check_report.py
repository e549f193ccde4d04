#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# Checks a `--report DIR` folder the way a browser and a CI would meet it, and a JUnit file:
#   check_report.py report DIR      index.html parses (every element closed in order), needs no
#                                   JavaScript and loads nothing external, every image or link it
#                                   names exists in DIR; summary.json parses. Prints the paths of
#                                   the files the page shows, one a line.
#   check_report.py junit FILE      the XML parses; prints "tests failures" of the suite and each
#                                   failing test case's name.
import json
import os
import sys
import xml.etree.ElementTree as ET
from html.parser import HTMLParser
from urllib.parse import unquote, urlparse

VOID = {"meta", "img", "br", "hr", "link", "input", "source", "wbr", "area", "base", "col", "embed", "track"}


class Page(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack, self.urls, self.errors, self.sections, self.in_h2, self.text = [], [], [], [], False, ""

    def handle_starttag(self, tag, attrs):
        if tag == "script":
            self.errors.append("a <script> element")
        if tag == "link" or tag == "iframe" or tag == "object":
            self.errors.append(f"a <{tag}> element")
        for name, value in attrs:
            if name.startswith("on"):
                self.errors.append(f"an event handler attribute {name}")
            if name in ("src", "href", "srcset", "data", "poster", "action") and value is not None:
                self.urls.append(value)
            if name == "style" and value and "url(" in value:
                self.errors.append("a url() in a style attribute")
        if tag not in VOID:
            self.stack.append(tag)
        if tag == "h2":
            self.in_h2, self.text = True, ""

    def handle_endtag(self, tag):
        if tag in VOID:
            return
        if not self.stack or self.stack[-1] != tag:
            self.errors.append(f"</{tag}> closes <{self.stack[-1] if self.stack else 'nothing'}>")
            return
        self.stack.pop()
        if tag == "h2":
            self.in_h2 = False
            self.sections.append(self.text.split(" — ")[0].strip())

    def handle_data(self, data):
        if self.in_h2:
            self.text += data
        if self.stack and self.stack[-1] == "style" and ("url(" in data or "@import" in data):
            self.errors.append("an external resource in <style>")


def report(folder):
    with open(os.path.join(folder, "index.html"), encoding="utf-8") as f:
        page = Page()
        page.feed(f.read())
        page.close()
    if page.stack:
        page.errors.append(f"unclosed elements {page.stack}")
    for url in page.urls:
        parts = urlparse(url)
        if parts.scheme or parts.netloc or url.startswith("/"):
            page.errors.append(f"an external or absolute URL {url}")
        elif not os.path.isfile(os.path.join(folder, unquote(parts.path))):
            page.errors.append(f"{url} names no file in the report")
    with open(os.path.join(folder, "summary.json"), encoding="utf-8") as f:
        json.load(f)
    if page.errors:
        print("\n".join(page.errors), file=sys.stderr)
        sys.exit(1)
    print("\n".join(page.sections))


def junit(file):
    root = ET.parse(file).getroot()
    suites = [root] if root.tag == "testsuite" else root.findall("testsuite")
    cases = [c for s in suites for c in s.findall("testcase")]
    failing = [c.get("name") for c in cases if c.find("failure") is not None]
    declared_tests = sum(int(s.get("tests")) for s in suites)
    declared_failures = sum(int(s.get("failures")) for s in suites)
    if declared_tests != len(cases) or declared_failures != len(failing):
        print(f"the counts ({declared_tests}, {declared_failures}) disagree with the test cases", file=sys.stderr)
        sys.exit(1)
    print(len(cases), len(failing))
    print("\n".join(failing))


if __name__ == "__main__":
    {"report": report, "junit": junit}[sys.argv[1]](sys.argv[2])
