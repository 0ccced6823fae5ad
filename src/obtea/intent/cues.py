"""The cue words of the clause reading: which words negate, condition, report, refer back.

Plain word sets (lower-case token texts) that :mod:`obtea.intent.clause_reader` and the
cross-clause passes (:mod:`obtea.intent.passes`) test tokens against. They are the language
of requests in general, not of one domain: a domain's own words come from its lexicon
(:mod:`obtea.intent.lexicon`).
"""

from __future__ import annotations

from .clauses import CONNECTIVE_WORDS

NEGATORS = {"not", "never", "no", "avoid", "refrain", "stop", "nothing", "none", "neither", "nor", "prevent"}
CANCEL_NEGATION = {"forget", "fail", "hesitate"}  # "don't forget to ..." asks for it
#: "no matter what", "no problem": a "no" that negates nothing.
NOT_NEGATING_AFTER_NO = {"matter", "problem", "worries", "worry", "rush", "hurry", "doubt"}
#: Words opening a clause that is no request: a condition, and subjects of a report.
CONDITIONS = {"if", "when", "whenever", "unless", "because"}
SUBJECTS = {"i", "we", "someone", "somebody", "he", "she", "they", "you"}
PAST = {"dropped", "left", "spilled", "spilt", "forgot", "lost", "broke", "made", "got", "had", "was",
         "were", "did", "put", "took", "brought", "came", "went", "saw", "finished", "already"}
OPENERS = {"oh", "so", "well", "hey", "hi", "hello", "um", "and", "ok", "okay", "also", "by"}
#: Prepositions before a place ("to the patio": a place the domain may not have).
PLACE_PREPOSITIONS = {"to", "at", "on", "onto", "into", "in", "inside"}
#: Prepositions that open a second place for the things of the request before ("put the
#: sandals next to the shelf and on the floor").
PLACE_OPENERS = PLACE_PREPOSITIONS | {"under", "underneath", "beneath", "next", "beside", "near", "behind",
                                      "above", "over", "atop"}
#: Quantifiers before a singular noun that mean all its objects.
EVERY = {"every", "each", "all", "both"}
#: Words that may stand between such a quantifier and its noun ("all of the", "each of my").
QUANTIFIER_GAP = {"the", "of", "my", "our", "your", "these", "those", "this", "that"}
#: Words that stand for several things named earlier.
PLURAL_ANAPHORS = {"them", "they", "both", "those", "these"}
#: Words that stand for something named earlier ("put it down", "whip one up").
ANAPHORS = {"it", "them", "they", "one", "those", "these", "both", "there"}
#: Words that wrap a request without changing it ("make sure", "please"): never phrase words.
WRAPPERS = {("make", "sure"), ("make", "certain"), ("see", "to")}
DETERMINERS = {"a", "an", "some", "the", "my", "any", "this", "that", "our", "your", "more"}
SPEAKER = {("i", "am"), ("we", "are"), ("i", "will", "be"), ("we", "will", "be"), ("i", "sit"), ("my", "table", "is")}
PRONOUNS = {"me", "us", "i", "you", "it", "them"}
#: Words that never name an object the domain lacks (for "no object '...'" reports).
COMMON = {
    "moment", "minute", "second", "while", "time", "bit", "lot", "way", "thing", "something", "one",
    "area", "place", "spot", "side", "good", "nice", "little", "favor", "favour", "hand", "heads",
    "please", "thanks", "sure", "same", "other", "rest", "order", "serving", "cup", "glass", "bottle",
    "bag", "piece", "plate", "bowl", "can", "box", "couple", "few", "pair", "quick", "look", "chance",
    "room", "here", "there", "now", "today", "again", "too", "very", "fresh", "hot", "cold", "new",
    "clean", "treat", "kind", "sort", "type", "delivery", "help", "favourite", "favorite",
    "least", "most", "case", "all", "once", "end", "front", "back", "middle", "corner", "top", "general",
    "addition", "particular", "fact", "mind", "future", "meantime", "morning", "evening", "afternoon",
}
FUNCTION_WORDS = CONNECTIVE_WORDS | {"what", "which"}
#: Words too common to make a phrase match on their own, unless every slot is bound.
WEAK_WORDS = {"is", "are", "be", "to", "at", "on", "for", "in", "of", "from", "with", "by", "off",
              "over", "stays", "stay", "away", "up", "down", "the", "it", "there", "out", "into", "onto"}

#: Words asking to remedy what was just described ("please fix that", "can you sort it out").
REMEDIES = {("fix",), ("sort",), ("deal", "with"), ("take", "care", "of"), ("handle",), ("remedy",),
            ("do", "something", "about")}
#: Words after a remedy that point back at the described state.
REMEDY_OBJECTS = {"that", "it", "this", "them", "those", "these", "everything", "all"}
#: Words that take back the request before and give the one after instead ("or rather").
CORRECTIONS = {("or", "rather"), ("or", "actually"), ("or", "better"), ("no", "wait")}
#: Words opening a sentence that offer an alternative to the request before ("Otherwise, ...").
ALTERNATIVES = {"otherwise", "alternatively", "or"}
#: The only words besides an object's name in a request that names nothing but the object
#: ("a coffee, please", "a milk would be great"): wrappers of politeness, never a verb of its own.
BARE_REQUEST_WORDS = {"please", "thanks", "thank", "you", "would", "be", "great", "lovely", "nice", "perfect",
                      "too", "also", "as", "well", "another", "more", "for", "me", "us", "and", "then", "just"}
