#!/usr/bin/env python3
"""Writes out/web/index.html: the gallery of the web build, a row per lesson with its golden."""
import html, os, shutil, sys

src, out = sys.argv[1], sys.argv[2]
lessons = sorted(sys.argv[3:], key=lambda l: (l != "playground", l))  # the playground, then by number
os.makedirs(os.path.join(out, "golden"), exist_ok=True)
rows = []
for lesson in lessons:
    title = lesson
    readme = os.path.join(src, lesson, "README.md")
    if os.path.exists(readme):
        with open(readme, encoding="utf-8") as f:
            first = f.readline().strip()
        if first.startswith("# "):
            title = first[2:]
    golden = os.path.join(src, "tests", "golden", lesson + ".png")
    img = ""
    if os.path.exists(golden):
        shutil.copyfile(golden, os.path.join(out, "golden", lesson + ".png"))
        img = f'<img src="golden/{lesson}.png" width="256" alt="">'
    rows.append(f'<a class="lesson" href="{lesson}.html">{img}<span>{html.escape(title)}</span></a>')
page = """<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>ogl-tutorials on the web</title>
<link rel="icon" href="data:,">
<style>
body { font: 14px/1.4 sans-serif; margin: 16px; background: #f4f4f6; color: #222; }
#lessons { display: flex; flex-wrap: wrap; gap: 12px; }
a.lesson { display: flex; flex-direction: column; width: 256px; color: #235; text-decoration: none; }
a.lesson img { border: 1px solid #ccc; }
</style></head><body>
<h1>ogl-tutorials on the web</h1>
<p>Every lesson of the OpenGL 3.3 tutorials, built from the same sources for WebGL 2. The pictures are
the lessons' goldens (llvmpipe); each page runs the lesson itself, with its knobs beside the canvas.</p>
<div id="lessons">
""" + "\n".join(rows) + """
</div></body></html>
"""
with open(os.path.join(out, "index.html"), "w", encoding="utf-8") as f:
    f.write(page)
print(f"make_index: wrote {os.path.join(out, 'index.html')} ({len(lessons)} lessons)")
