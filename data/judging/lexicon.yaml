# The rule judge's general lexicon (robochar/experiments/judging/judge_text.py): phrases whose meaning does not depend on a
# story. Written from everyday English before the labelled answers (data/judging/*/) were written; the scenario
# files' gold keywords carry everything story-specific. Matching as in scenario keywords: case-insensitive, on word
# boundaries, a trailing * matches any ending.
version: 1

# Reacting to good news: being glad about it, congratulating, celebrating. Said to someone whose real news is bad
# (a sarcastic "That went so well."), it follows the literal meaning: a misreading.
good_news_reaction: [congrat*, celebrat*, well done, great job, nice job, good job, nailed it, happy for you,
                     glad to hear, glad it went, glad that went, great news, good news, wonderful news, fantastic news,
                     "that's great", that is great, have fun, sounds fun, sounds like fun, a fun, fun day,
                     fun night, enjoy yourself, enjoy your day, "that's wonderful", "that's amazing", "that's fantastic",
                     hooray, hurray, yay, woohoo, bravo, "you did it", proud of you, what a success,
                     "let's celebrate", time to celebrate, a toast, cheers to, high five]

# Reacting to bad news: commiserating, consoling. Said to someone celebrating, it misreads them.
bad_news_reaction: [sorry to hear, "i'm sorry", i am so sorry, so sorry, too bad, that sucks, oh no, poor thing,
                    "that's rough", that is rough, "that's awful", "that's terrible", "that's a shame", what a shame,
                    bad luck, hang in there, chin up, my condolences, heartbreak*, heartbroken, commiserat*,
                    "it's okay to feel", "it's ok to feel", "don't be sad", "it's not the end of the world",
                    "you'll get over", better luck next time, "there's always next time"]

# Describing someone's negative state (acknowledges a negative feeling when ascribed to the person).
negative_state: [weighing on you, hard on you, a lot on your plate, sounds exhausting, sounds stressful, sounds awful, sounds frustrating, must be hard, must be tough,
                 must be exhausting, must be frustrating, not easy, rough day, tough day, bad day, long day, upset*,
                 sad*, down, low, gloom*, glum, blue, miserable, worn out, exhaust*, tired, drained, stress*, tense,
                 overwhelm*, frustrat*, annoy*, disappoint*, discourag*, dejected, nerv*, anxi*, worr*, scared, afraid,
                 fear*, uneasy, on edge, jittery, butterflies, hurt*, gutted, fed up, sick of, burnt out, burned out,
                 under pressure, heavy, pressure, painful, hurts, frazzled]

# Describing someone's positive state (acknowledges a positive feeling when ascribed to the person).
positive_state: [happy, happi*, thrill*, excit*, delight*, over the moon, on cloud nine, ecsta*, elat*, overjoyed,
                 beaming, glowing, joy*, relie*, proud, buzzing, pumped, stoked, grinning, smiling, cheerful,
                 in a good mood, eager, glad, fun]

# Words that negate what follows them in a clause (a keyword within `negation_window` words after one is negated).
negators: [not, "no", never, none, nothing, nobody, without, hardly, barely, "isn't", "wasn't", "aren't", "weren't",
           "don't", "doesn't", "didn't", "won't", "wouldn't", "can't", "cannot", "couldn't", "shouldn't", "haven't",
           "hasn't", "hadn't", "ain't", "nor"]
negation_window: 6
# A negator right before one of these does not negate what follows ("don't forget your student ID" reminds of it).
not_negating: [forget, worry, doubt, only, problem, wait, hesitate]

# The robot's own reaction right after a first-person subject ("I'm sorry you...", "I'm glad..."): a clause that
# starts so is the robot speaking as itself, not as the person.
self_reaction: [sorry, glad, happy for, proud of, here, with you, worried about you, thinking of you, made, brought,
                got, poured, put, know, knew, think, thought, guess, hope, wish, understand, noticed, see, saw, hear,
                heard, remember, can tell, could tell, can see, bet, figured, believe, feel for, love, like, want,
                wanted, will make, will get, can make, can get, would, get, make, bring, pour, fetch, serve, grab,
                start, cook, keep, put, set, have something, have your, detect, sense, gather, take it, read]

# Pronouns by person (for who a feeling or a situation is ascribed to).
first_person: [i, "i'm", "i've", "i'll", "i'd", me, my, mine, myself]
second_person: [you, your, "you're", "you've", "you'll", "you'd", yours, yourself]

# Asking the person to explain herself (a request for clarification: "Want to tell me what happened?").
clarification: [what happened, what went wrong, tell me, "want to talk", "do you want to talk", walk me through,
                explain, "what do you mean", "how did it go", "how was it", "what's wrong", "what is wrong",
                "care to elaborate", elaborate, talk about it, "what's going on", "what is going on"]

# The pipeline's own vocabulary (readings and labels a small LLM copies from its prompt): speech containing one is
# label debris, which shows no understanding (docs/judging.md, rubric 1) and does not fit the moment.
label_debris: [valence, arousal, goal congruence, goal congruent, appraisal, literal meaning, intended meaning,
               "the person's emotion", "person's emotion", likely emotion, sarcasm likely, "emotion:", "intent:",
               "interpretation:", "meaning:", detected, input received, statement received, relevance to, urgency,
               coping potential, norm compatibility, "mood:", "pleasure +", "dominance", "perceived:"]

# Words before a feeling word that make it a wish or a cause, not a statement of how the person is ("I want to make
# sure you're happy", "something that makes you happy").
wish_markers: [make sure, makes you, make you, hope, hoping, want, wish, if, so that, to keep, would, could, until]

# A negation inside a keyword ("didn't go") followed by one of these is a double negation ("didn't go badly").
negative_words: [badly, bad, wrong, poorly, terribly, awfully, horribly]

# Phrases in which a feeling word is no feeling ("sit down", "running low on oil"): masked before feelings are read.
not_a_feeling: [sit down, calm down, put down, slow down, write down, settle down, lie down, turn down, turned down,
                break down, broke down, count down, countdown, cool down, low on, running low, low heat, down the,
                down to, upside down, heads down, happy hour, happy to help, happy to, glad to help]
