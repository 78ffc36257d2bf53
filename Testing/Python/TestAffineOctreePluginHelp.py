"""The plugin's help pages (the Properties panel's "?" and Help > ParaView Help): every proxy in the
server-manager XML has its page, which carries the proxy's description and every documented
property's text, and the plugin library embeds the compiled help (.qch) ParaView shows them from.

Usage: python3 TestAffineOctreePluginHelp.py PLUGIN_XML_FOLDER HELP_FOLDER PLUGIN.so"""
import base64
import glob
import html
import os
import re
import sys
import xml.etree.ElementTree as ElementTree

xml_folder, help_folder, plugin_file = sys.argv[1:4]
failures = []


def check(condition, message):
    if not condition:
        failures.append(message)
        print("FAILED:", message)


def words(text):
    return " ".join(text.split())


def page_text(path):
    with open(path, encoding="utf-8") as stream:
        return words(html.unescape(re.sub(r"<[^>]*>", " ", stream.read())))


pages = properties = 0
for xml_file in sorted(glob.glob(os.path.join(xml_folder, "*.xml"))):
    for group in ElementTree.parse(xml_file).getroot().iter("ProxyGroup"):
        for proxy in group:
            documentation = proxy.find("Documentation")
            if documentation is None:
                continue
            page = os.path.join(help_folder, "%s.%s.html" % (group.get("name"), proxy.get("name")))
            if not os.path.exists(page):
                check(False, "%s has a help page %s" % (proxy.get("name"), page))
                continue
            pages += 1
            text = page_text(page)
            for part in (documentation.get("long_help", ""), documentation.text or ""):
                check(words(part) in text, "%s's page says: %s" % (proxy.get("name"), words(part)[:60]))
            for prop in proxy:
                prop_documentation = prop.find("Documentation")
                if prop.get("name") and prop_documentation is not None:
                    properties += 1
                    check(words(prop_documentation.text or "") in text,
                          "%s's page documents %s" % (proxy.get("name"), prop.get("name")))
check(pages == 6, "help pages for the encoder, decoder, reader, writer, piece reader and piece writer (%d)"
      % pages)

# ProcessXML stores the .qch in the library as base64 text; the first bytes start its first line.
with open(os.path.join(help_folder, "AffineOctree.qch"), "rb") as stream:
    qch_start = base64.b64encode(stream.read(30))
with open(plugin_file, "rb") as stream:
    check(qch_start in stream.read(), "%s embeds AffineOctree.qch" % plugin_file)

print("plugin help: %d pages, %d properties checked" % (pages, properties))
sys.exit(1 if failures else 0)
