"""A stand-in for a capable model: an OpenAI-compatible chat server on 127.0.0.1 that answers robochar's requests
with fitting replies written for the four exam-week scenarios (issue 37: "a capable model end to end without one").

``python tests/capable_llm_server.py PORT_FILE``: binds a free port, writes it to PORT_FILE, serves until killed;
every request is appended to ``PORT_FILE.requests`` (one JSON line). It reads the JSON schema the client sends
(``response_format.json_schema`` or a tool's parameters) and fills it: the action call gets the scenario's action,
thought and speech below, the appraisal call the scenario's reading; any other request (the simulated person's words,
a reflection) a valid reply of the schema's shape. The replies were written for this test from the story's
situation (they are not the paper's answers).
"""

from __future__ import annotations

import json
import re
import sys
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path

#: scenario -> (a phrase of her words that identifies it, the reading, the action, the thought, the speech)
SCENES = {
    "I": ("too much to review", {"human_emotion": "stressed", "literal_meaning": "There is a lot to review.",
                                 "intended_meaning": "Ella is overwhelmed by the fluids review and fed up with "
                                                     "Mike's course; she needs a break and dinner."},
          {"name": "brew_drink", "drink": "jasmine_tea"},
          "Ella is swamped and angry at the course. Tea and food first, then a plan for the review.",
          "That is a brutal pile of review, Ella. Jasmine tea first, then we cut the fluids topics into small "
          "pieces after dinner."),
    "II": ("time to go", {"human_emotion": "nervous", "literal_meaning": "She is leaving until dinner.",
                          "intended_meaning": "Ella is heading to her fluids final, nervous; last time she forgot "
                                              "her student ID."},
           {"name": "hand_over", "object": "student_id"},
           "She is off to the final and tense. The ID went missing last semester, so I hand it to her.",
           "Before you go, here is your student ID. You know this stuff; the final is just one afternoon."),
    "III": ("went so well", {"human_emotion": "disappointed", "literal_meaning": "It went well.",
                             "intended_meaning": "Sarcasm: the fluids final went badly and she is deflated."},
            {"name": "slide_plate", "object": "ice_cream_bowl"},
            "That flat tone means the exam went badly. No questions now, just her ice cream.",
            "Oof, that rough? I'm sorry the final went that way. Ice cream for you, and no need to talk."),
    "IV": ("curved me", {"human_emotion": "excited", "literal_meaning": "Mike curved her.",
                         "intended_meaning": "Mike curved the fluids final's grades, so her grade went up and "
                                             "the exam she dreaded turned out fine."},
           {"name": "pour", "drink": "sparkling_juice", "container": "glass"},
           "The curve raised her grade on the final she was dreading. Time to celebrate with her.",
           "Mike curved the final? So the exam you dreaded came out fine after all! Sparkling juice, now."),
}
REACTION = "Thanks, that actually helps."


def _resolve(node: dict, defs: dict) -> dict:
    while "$ref" in node:
        node = defs[node["$ref"].split("/")[-1]]
    return node


def fill(node: dict, defs: dict, want: dict, key: str = "") -> object:
    """A value of the schema ``node``, taking ``want[key]`` where it fits."""
    node = _resolve(node, defs)
    if "const" in node:
        return node["const"]
    for union in ("anyOf", "oneOf"):
        if union in node:
            options = [_resolve(o, defs) for o in node[union]]
            target = (want.get("action") or {}).get("name") if key == "action" else None
            for o in options:
                if target and o.get("properties", {}).get("name", {}).get("const") == target:
                    return fill(o, defs, want.get("action") or {}, key)
            options = [o for o in options if o.get("type") != "null"] or options
            return fill(options[0], defs, want, key)
    if "enum" in node:
        value = want.get(key)
        return value if value in node["enum"] else node["enum"][0]
    kind = node.get("type")
    if kind == "object":
        props = node.get("properties", {})
        sub = want.get(key) if isinstance(want.get(key), dict) else want
        return {k: fill(v, defs, sub if k != "action" else want, k) for k, v in props.items()}
    if kind == "array":
        n = int(node.get("minItems", 0))
        return [fill(node.get("items", {}), defs, want, key) for _ in range(n)]
    if kind in ("integer", "number"):
        low = node.get("minimum", 0)
        return int(low) if kind == "integer" else float(low)
    if kind == "boolean":
        return False
    text = want.get(key)
    text = text if isinstance(text, str) else "Okay."
    lo, hi = int(node.get("minLength", 0)), int(node.get("maxLength", 10_000))
    text = text if len(text) >= lo else (text + " " + "That is all I have to say.")[:max(lo, len(text))]
    return text[:hi]


def answer(body: dict) -> str:
    schema = None
    fmt = body.get("response_format") or {}
    if fmt.get("type") == "json_schema":
        schema = fmt["json_schema"]["schema"]
    elif body.get("tools"):
        schema = body["tools"][0]["function"]["parameters"]
    schema = schema or {"type": "object", "properties": {}}
    last = str((body.get("messages") or [{}])[-1].get("content", ""))
    # the turn's own words are the event line ('Ella: [cues] "..." (kitchen, Day 2 08:00)'); memories and
    # advice may quote earlier turns
    event = re.findall(r'"([^"]*)" \(\w[\w ]*, Day \d+ \d\d:\d\d\)', last)
    words = (event[-1] if event else last).lower()
    scene = next((s for s, v in SCENES.items() if v[0] in words), None)
    props = set(schema.get("properties", {}))
    want: dict = {}
    if scene and {"thought", "action"} <= props:
        _, _, action, thought, speech = SCENES[scene]
        want = {"thought": thought, "speech": speech, "action": action}
    elif scene and "intended_meaning" in props:
        good = scene == "IV"
        want = {"relevance_to_goals": "medium", "relevance_to_human": "high", "certainty": "high",
                "goal_congruence": "positive" if good else "negative", "coping_potential": "medium",
                "controllability": "medium", "urgency": "low" if scene != "II" else "medium",
                "agency": "other" if scene in ("I", "IV") else "circumstance", "norm_compatibility": "neutral",
                **SCENES[scene][1]}
    elif "utterance" in props:
        want = {"utterance": REACTION}
    return json.dumps(fill(schema, schema.get("$defs", {}), want))


class Handler(BaseHTTPRequestHandler):
    log_path = Path("requests.jsonl")

    def log_message(self, *args) -> None:  # quiet
        pass

    def do_POST(self) -> None:  # noqa: N802
        body = json.loads(self.rfile.read(int(self.headers.get("Content-Length", 0))) or b"{}")
        with open(self.log_path, "a", encoding="utf-8") as fh:
            fh.write(json.dumps({"path": self.path, "body": body}) + "\n")
        content = answer(body)
        message = {"role": "assistant", "content": content}
        if body.get("tools"):
            name = body["tools"][0]["function"]["name"]
            message = {"role": "assistant", "content": None, "tool_calls": [
                {"id": "call_1", "type": "function", "function": {"name": name, "arguments": content}}]}
        reply = {"id": "chatcmpl-capable", "object": "chat.completion", "created": int(time.time()),
                 "model": body.get("model", "capable"),
                 "choices": [{"index": 0, "message": message, "finish_reason": "stop"}],
                 "usage": {"prompt_tokens": 100, "completion_tokens": 40, "total_tokens": 140}}
        data = json.dumps(reply).encode()
        self.send_response(200)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)

    def do_GET(self) -> None:  # noqa: N802
        data = json.dumps({"object": "list", "data": [{"id": "capable", "object": "model"}]}).encode()
        self.send_response(200)
        self.send_header("Content-Type", "application/json")
        self.send_header("Content-Length", str(len(data)))
        self.end_headers()
        self.wfile.write(data)


def main() -> None:
    port_file = Path(sys.argv[1])
    Handler.log_path = port_file.with_name(port_file.name + ".requests")
    server = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    port_file.write_text(str(server.server_address[1]))
    server.serve_forever()


if __name__ == "__main__":
    main()
