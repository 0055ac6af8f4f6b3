// Prompt flow: recovery after failures — pick an offered action that avoids them.
fn build(h, memory) {
    let text = "Recent failures:\n";
    for f in h.failures() { text += "- " + f.kind + ": " + f.detail + "\n"; }
    text += "\nAvailable actions:\n";
    let actions = [];
    for a in h.offered_actions() {
        text += "- \"" + a.id + "\": " + a.description + "\n";
        actions.push(a.id);
    }
    text += "Choose one action that avoids repeating the failures. Reply with JSON only: " +
        "{\"reason\": \"...\", \"action\": \"<offered action id>\"}";
    // `actions`: the ids a reply's action is one of (a strict reply schema's enum).
    #{ role: "recover", system: "You help an embodied navigation agent recover.", text: text, images: [],
       actions: actions, state: #{ failures: h.failures(), offered: h.offered_actions() } }
}
