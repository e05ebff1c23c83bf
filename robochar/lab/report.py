"""What a lab session leaves in its run folder at the end: the mood plot, the last arm motion, metrics.json."""

from __future__ import annotations

from pathlib import Path

from robochar.experiments.running import runfolder as rf
from robochar.lab.session import LabSession


def session_metrics(session: LabSession) -> dict:
    """Per turn: perceived emotion and sarcasm, the robot's emotion, the action, the texts' and the action's
    provenance; memory counts; calls; the lead that ran."""
    turns = [{"turn": v.index, "time": v.time, "said": v.said,
              "perceived_emotion": v.perception.get("emotion"), "sarcasm": v.perception.get("sarcasm"),
              "robot_emotion": v.emotion.get("name"), "mood": v.mood.get("label"),
              "action": v.action["name"], "args": v.action["args"], "provenance": v.provenance,
              "action_provenance": v.action_provenance,
              "retrieved": [m["id"] for m in v.memories], "arm_success": None if v.arm is None else v.arm["success"]}
             for v in session.views]
    calls = session.llm.calls
    counts = {} if session.store is None else {k: session.store.count(k) for k in ("episodic", "semantic", "archived")}
    return {"run_id": session.run_dir.name, "robot": session.profile.name,
            "traits": session.profile.traits.as_labels(), "ablation": session.config.ablation,
            "backend": session.llm.backend, "lead": session.lead, "seed": session.config.seed,
            "n_turns": len(turns), "turns": turns,
            "memories": counts, "reflections": session.reflections, "llm_calls": len(calls),
            "repairs": sum(c.attempt > 0 for c in calls), "failed_calls": sum(not c.ok for c in calls)}


def write_session_report(session: LabSession, mood_fig=None) -> dict[str, Path]:
    """Write ``mood.png`` (from ``mood_fig``), ``arm_last_motion.html`` and ``metrics.json`` to the run folder.

    Returns:
        What -> path of every file written (the run folder's config, trace and call log included).
    """
    run = session.run_dir
    written: dict[str, Path] = {"run folder": run, "config": run / rf.CONFIG_FILE}
    for what, name in (("trace", rf.TRACE_FILE), ("LLM call log", rf.CALLS_FILE), ("reflections", rf.REFLECTIONS_FILE)):
        if (run / name).exists():
            written[what] = run / name
    if session.store is not None:
        session.store.flush()
        written["memory"] = run / "memory"
    if mood_fig is not None:
        written["mood plot"] = run / "mood.png"
        mood_fig.savefig(written["mood plot"], dpi=130)
    if session.viewer is not None and session.last_motion is not None:
        written["arm (last motion)"] = session.viewer.export_html(session.last_motion, run / "arm_last_motion.html",
                                                                  fps=20)
    written["metrics"] = run / rf.METRICS_FILE
    rf.write_json(written["metrics"], session_metrics(session))
    return written
