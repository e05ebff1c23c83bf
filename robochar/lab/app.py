"""The lab bench's controls: ipywidgets wired to a :class:`robochar.lab.session.LabSession`.

``LabApp()`` lays out the robot picker (a Table I robot or five trait levels), the ablation and the backend, the
person's utterance and cues, the turn log (perception, appraisal, emotion, memories, action, thought and speech with
provenance), the growing PAD mood plot, the meshcat view of the arm and the memory panel (list, reflect, forget by
id). ``app.start()`` and ``app.say(utterance, cues)`` do what the buttons do, so a papermill run of the notebook
drives the same code path as a person clicking.
"""

from __future__ import annotations

import html
from itertools import combinations

import ipywidgets as W
from IPython.display import display

from robochar.character import LEADS
from robochar.experiments.running.run import ABLATIONS
from robochar.lab.session import CUSTOM, LAB_BACKENDS, LEVELS, LabConfig, LabSession, robot_choices
from robochar.lab.view import TurnView, mood_figure
from robochar.personality import TRAITS

#: Every ablation the pipeline accepts: none, each switch, and their combinations.
ABLATION_CHOICES = ["none"] + ["+".join(c) for n in range(1, len(ABLATIONS) + 1) for c in combinations(ABLATIONS, n)]
_COLOURS = {"llm": "#1b7837", "copied": "#8c6d1f", "composed": "#b35806", "fallback": "#b2182b",
            "first_offer": "#4d7f99", "repaired": "#b35806"}
#: Badge labels of the texts' and the action's provenance values.
_LABELS = {"llm": "LLM-written", "copied": "copied from the pipeline", "composed": "composed",
           "fallback": "fallback", "first_offer": "ranker's first offer", "repaired": "repaired"}
_LAYOUT = W.Layout(width="auto")


def provenance_badge(value: str) -> str:
    """A small coloured HTML tag: LLM-written, copied from the pipeline's readings, composed from structure,
    fallback; for the action also the ranker's first offer or repaired."""
    label = _LABELS.get(value, value)
    return (f'<span class="robochar-prov robochar-prov-{value}" style="font-size:0.8em;color:white;'
            f'background:{_COLOURS.get(value, "#555")};border-radius:3px;padding:0 4px">{label}</span>')


def turn_html(view: TurnView) -> str:
    """The turn as an HTML block (one row per part; the speech and the emotion carry CSS classes for tests)."""
    rows = []
    for heading, text in view.lines():
        if heading in ("speech", "thought"):
            body = f"{html.escape(getattr(view, heading))} {provenance_badge(view.provenance[heading])}"
        elif heading == "action":  # the plain text's "[provenance]" becomes a badge
            body = f"{html.escape(text.replace(f' [{view.action_provenance}]', ''))} " \
                   f"{provenance_badge(view.action_provenance)}"
        elif heading == "appraisal":
            body = (f"{html.escape(view.meaning())} {provenance_badge(view.provenance['intended_meaning'])} "
                    f"<small>{html.escape(view.appraisal_terms())}</small>")
        elif heading == "memories" and view.memories:
            body = "<br>".join(
                f"<code>{html.escape(r['id'])}</code> score {r['score']:.2f} (recency {r['recency']:.2f}, importance "
                f"{r['importance']:.2f}, relevance {r['relevance']:.2f}) {html.escape(r['text'][:90])}"
                for r in view.memories)
        else:
            body = html.escape(text)
        rows.append(f'<tr class="robochar-{heading}"><th style="text-align:right;vertical-align:top;padding-right:8px">'
                    f"{heading}</th><td style='text-align:left'>{body}</td></tr>")
    return f'<table class="robochar-turn" data-turn="{view.index}">{"".join(rows)}</table><hr>'


def memories_html(rows: list[dict]) -> str:
    """The memory panel's table."""
    if not rows:
        return "<i>no memories</i>"
    head = "".join(f"<th>{k}</th>" for k in ("id", "kind", "time", "importance", "strength", "text"))
    body = "".join("<tr>" + "".join(f"<td style='text-align:left'>{html.escape(str(r[k]))}</td>"
                                    for k in ("id", "kind", "time", "importance", "strength", "text")) + "</tr>"
                   for r in rows)
    return f'<table class="robochar-memories"><tr>{head}</tr>{body}</table>'


class LabApp:
    """The notebook's widgets and the session they drive.

    Args:
        config: Initial values of the controls (robot, traits, ablation, backend, ...); the rest of the session's
            settings (arm, meshcat, runs_dir, scripted replies, ...) are taken from it when a robot is started.
        viewer_height: Height of the meshcat view (pixels).
    """

    def __init__(self, config: LabConfig | None = None, viewer_height: int = 360) -> None:
        self.base = config or LabConfig()
        self.session: LabSession | None = None
        self.viewer_height = viewer_height
        b = self.base
        self.robot = W.Dropdown(options=robot_choices(), value=b.robot if b.robot in robot_choices() else CUSTOM,
                                description="robot")
        self.name = W.Text(value=b.name, description="name")
        self.traits = {t: W.Dropdown(options=list(LEVELS), value=b.traits.get(t, "Medium"), description=t[:13])
                       for t in TRAITS}
        self.ablation = W.Dropdown(options=ABLATION_CHOICES, value=b.ablation, description="ablation")
        self.backend = W.Dropdown(options=list(LAB_BACKENDS), value=b.backend, description="backend")
        self.model = W.Text(value=b.model or "", description="model", placeholder="backend default")
        self.base_url = W.Text(value=b.base_url or "", description="base_url", placeholder="server address")
        self.lead = W.Dropdown(options=list(LEADS), value=b.lead, description="lead")
        self.start_button = W.Button(description="Start robot", button_style="primary")
        self.utterance = W.Text(description="says", placeholder="what the person says", layout=W.Layout(width="60%"))
        self.cues = W.Text(description="cues", placeholder="tone, face, gestures", layout=W.Layout(width="60%"))
        self.say_button = W.Button(description="Say", button_style="success", disabled=True)
        self.status = W.HTML("<i>pick a robot and press Start robot</i>")
        self.log = W.VBox([])
        self.mood_img = W.Image(format="png")
        self.mood_note = W.HTML("")
        self.viewer_box = W.HTML("")
        self.mem_list = W.HTML("")
        self.mem_id = W.Text(description="memory id")
        self.mem_refresh = W.Button(description="List memories")
        self.mem_reflect = W.Button(description="Reflect on the day")
        self.mem_forget = W.Button(description="Forget", button_style="danger")
        self.mem_status = W.HTML("")
        self.start_button.on_click(lambda _: self._guard(self.start))
        self.say_button.on_click(lambda _: self._guard(lambda: self.say(self.utterance.value, self.cues.value)))
        self.utterance.continuous_update = False
        self.mem_refresh.on_click(lambda _: self._guard(self.refresh_memories))
        self.mem_reflect.on_click(lambda _: self._guard(self.reflect))
        self.mem_forget.on_click(lambda _: self._guard(lambda: self.forget(self.mem_id.value)))
        self.robot.observe(lambda _: self._show_traits(), names="value")
        self._show_traits()
        self.widget = self._layout()

    # ------------------------------------------------------------------------------------------------ layout
    def _layout(self) -> W.Widget:
        traits = W.VBox([self.name, *self.traits.values()])
        setup = W.HBox([W.VBox([self.robot, self.ablation, self.backend, self.model, self.base_url, self.lead,
                                self.start_button]), traits])
        self._traits_box = traits
        talk = W.VBox([self.utterance, self.cues, W.HBox([self.say_button, self.status])])
        memory = W.VBox([W.HBox([self.mem_refresh, self.mem_reflect]), W.HBox([self.mem_id, self.mem_forget]),
                         self.mem_status, self.mem_list])
        side = W.VBox([W.HTML("<b>mood</b>"), self.mood_note, self.mood_img, W.HTML("<b>the arm</b>"), self.viewer_box])
        tabs = W.Tab(children=[W.HBox([W.VBox([talk, self.log], layout=W.Layout(width="58%")), side]), memory])
        tabs.set_title(0, "talk")
        tabs.set_title(1, "memory")
        return W.VBox([setup, tabs])

    def _show_traits(self) -> None:
        custom = self.robot.value == CUSTOM
        for w in [self.name, *self.traits.values()]:
            w.layout.display = None if custom else "none"

    def _guard(self, fn) -> None:
        """Run a button's action; show an error in the status line instead of losing it in the log."""
        try:
            fn()
        except Exception as err:  # noqa: BLE001 - a widget callback has nowhere else to report
            self.status.value = f'<span style="color:#b2182b">{type(err).__name__}: {html.escape(str(err))}</span>'
            raise

    def _ipython_display_(self) -> None:
        display(self.widget)

    # ------------------------------------------------------------------------------------------------ actions
    def config(self) -> LabConfig:
        """The session settings the controls describe."""
        from dataclasses import replace

        return replace(self.base, robot=self.robot.value, name=self.name.value,
                       traits={t: w.value for t, w in self.traits.items()}, ablation=self.ablation.value,
                       backend=self.backend.value, model=self.model.value or None,
                       base_url=self.base_url.value or None, lead=self.lead.value,
                       run_id=self.base.run_id if self.session is None else None)  # a restart: a new run folder

    def start(self) -> LabSession:
        """(Re)start the robot the controls describe (closes the previous session's viewer)."""
        if self.session is not None:
            self.session.close()
        self.status.value = "<i>starting...</i>"
        self.session = LabSession(self.config())
        self.log.children = []
        self.say_button.disabled = False
        if self.session.viewer is not None:
            self.viewer_box.value = self.session.viewer.jupyter_cell(height=self.viewer_height).data
        else:
            self.viewer_box.value = "<i>arm off</i>"
        self._draw_mood()
        self.refresh_memories()
        p = self.session.profile
        self.status.value = (f"{html.escape(p.name)} ready ({', '.join(f'{t} {v}' for t, v in p.traits.as_labels().items())}); "
                             f"{html.escape(self.session.lead)} leads; "
                             f"run folder <code>{html.escape(str(self.session.run_dir))}</code>")
        return self.session

    def say(self, utterance: str, cues: str = "") -> TurnView:
        """One turn: what the Say button does."""
        if self.session is None:
            raise RuntimeError("press Start robot first (LabApp.start())")
        self.status.value = "<i>thinking (appraisal, then action: two LLM calls)...</i>"
        self.say_button.disabled = True
        try:
            view = self.session.turn(utterance, cues)
        finally:
            self.say_button.disabled = False
        self.log.children = (W.HTML(turn_html(view)), *self.log.children)
        self._draw_mood()
        self.refresh_memories()
        self.status.value = f"turn {view.index + 1} done: <b class='robochar-emotion'>" \
                            f"{html.escape(view.emotion.get('name', 'no emotion (ablated)'))}</b>"
        self.utterance.value = ""
        return view

    def _draw_mood(self) -> None:
        """Redraw the PAD mood plot (a PNG image widget: the same in JupyterLab, papermill and tests)."""
        import io

        import matplotlib.pyplot as plt

        if not self.session or not self.session.mood_history:
            self.mood_note.value, self.mood_img.value = "<i>no mood (no_emotion ablation)</i>", b""
            return
        fig = mood_figure(self.session.mood_history)
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=110)
        plt.close(fig)
        self.mood_note.value, self.mood_img.value = "", buf.getvalue()

    def refresh_memories(self) -> None:
        """Show the robot's memories in the memory panel."""
        if self.session is not None:
            rows = self.session.memories()
            self.mem_list.value = memories_html(rows) if self.session.store is not None else "<i>memory is off</i>"

    def reflect(self) -> list[str]:
        """Run the day's reflection and show what it added."""
        ids = self.session.reflect()
        self.mem_status.value = f"reflection added {len(ids)} memories: {html.escape(', '.join(ids) or '-')}"
        self.refresh_memories()
        return ids

    def forget(self, memory_id: str) -> list[dict]:
        """Forget a memory by id and show what went."""
        removed = self.session.forget(memory_id)
        self.mem_status.value = "forgot " + html.escape(", ".join(r["id"] for r in removed))
        self.mem_id.value = ""
        self.refresh_memories()
        return removed

    def close(self) -> None:
        if self.session is not None:
            self.session.close()
