// Prompt flow: recovery after failures — pick an offered action that avoids them.
fn build(h, memory) {
    let text = "Recent failures:\n";
    for f in h.failures() { text += "- " + f.kind + ": " + f.detail + "\n"; }
    text += "\nAvailable actions:\n";
    for a in h.offered_actions() { text += "- \"" + a.id + "\": " + a.description + "\n"; }
    text += "Choose one action that avoids repeating the failures. Reply with JSON only: " +
        "{\"action\": \"<offered action id>\", \"reason\": \"...\"}";
    #{ role: "recover", system: "You help an embodied navigation agent recover.", text: text, images: [],
       state: #{ failures: h.failures(), offered: h.offered_actions() } }
}
