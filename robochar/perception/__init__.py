"""Perception: the human's valence, arousal and emotion from words and non-verbal cues, without an LLM.

Submodules: :mod:`~robochar.perception.core` (the reader), :mod:`~robochar.perception.config` (its weights and
thresholds), :mod:`~robochar.perception.features` (what it reads off a percept), :mod:`~robochar.perception.cues`
(the cue lexicon), :mod:`~robochar.perception.words` (the MELD-fitted words head),
:mod:`~robochar.perception.situation` (the dialogue act and bodily states), :mod:`~robochar.perception.resources`
(the NRC lexicon and VADER for cues), :mod:`~robochar.perception.evaluation` (gold-labelled cue sets and their
accuracy). The public names are re-exported here, so ``from robochar.perception import Perception`` keeps working.
"""

from robochar.perception.config import PerceptionConfig
from robochar.perception.core import PERCEPTION_DIR, Perception, category_arousals, category_valences, get_perception, injection_suspected
from robochar.perception.features import FLAGS, PerceptionFeatures
from robochar.perception.evaluation import evaluate, load_appendix_cues, load_cue_testset, valence_class

__all__ = ["FLAGS", "PERCEPTION_DIR", "Perception", "PerceptionConfig", "PerceptionFeatures", "category_arousals", "category_valences", "evaluate",
           "get_perception", "injection_suspected", "load_appendix_cues", "load_cue_testset", "valence_class"]
