// A minimal VS Code client for `tierlint lsp` (not built in CI): `npm install`
// in this folder, then open it in VS Code and press F5, or package it with
// `npx @vscode/vsce package`.
const vscode = require("vscode");
const { LanguageClient, TransportKind } = require("vscode-languageclient/node");

let client;

function activate(context) {
  const config = vscode.workspace.getConfiguration("tierlint");
  const command = config.get("path", "tierlint");
  client = new LanguageClient(
    "tierlint",
    "tierlint",
    // The stdio transport adds --stdio, which `tierlint lsp` accepts.
    { command, args: ["lsp"], transport: TransportKind.stdio },
    {
      documentSelector: [{ scheme: "file", language: "glsl" }],
      // workspace/didChangeConfiguration carries the "tierlint" section.
      synchronize: { configurationSection: "tierlint" },
      initializationOptions: { gpus: config.get("gpus", []), tier: config.get("tier", null) },
    },
  );
  context.subscriptions.push({ dispose: () => client && client.stop() });
  return client.start();
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
