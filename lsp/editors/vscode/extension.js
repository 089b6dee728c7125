// The relit extension for VS Code: runs `relit lsp` over stdio for RSL files (language `rsl`, `*.sl`) through
// vscode-languageclient, passes the `relit.*` settings to the server, and shows the profile the server reports after
// a "Make editable" / "Make fixed" code lens (the `relit/profile` notification) in the status bar.
'use strict';

const vscode = require('vscode');
const { LanguageClient, TransportKind } = require('vscode-languageclient/node');

/** @type {LanguageClient | undefined} */
let client;

/** The settings the server reads at `initialize` (and again through `workspace/configuration`). */
function initializationOptions() {
  const config = vscode.workspace.getConfiguration('relit');
  return {
    includePaths: config.get('includePaths', []),
    defines: config.get('defines', []),
    diagnosticsDelayMs: config.get('diagnosticsDelayMs', 40),
  };
}

/** `{shader, complete, varying, dynamic, parameter, editable}` as one status-bar line. */
function showProfile(item, report) {
  if (!report || !report.shader || !report.complete || !report.dynamic) {
    return;
  }
  const made = report.parameter ? ` (${report.parameter} ${report.editable ? 'editable' : 'fixed'})` : '';
  item.text = `$(flame) ${report.shader}: ${report.dynamic.instructions} of ${report.complete.instructions} re-run per edit${made}`;
  item.tooltip = new vscode.MarkdownString(
    [
      `**${report.shader}**${made}: instructions per shading point`,
      '',
      '| | Complete | Varying | Dynamic |',
      '|---|---:|---:|---:|',
      ...['instructions', 'arithmetic', 'texture', 'conditionals', 'loops'].map(
        (row) => `| ${row} | ${report.complete[row]} | ${report.varying ? report.varying[row] : ''} | ${report.dynamic[row]} |`,
      ),
    ].join('\n'),
  );
  item.show();
}

async function activate(context) {
  const command = vscode.workspace.getConfiguration('relit').get('serverPath') || 'relit';
  // TransportKind.stdio adds `--stdio`, which `relit lsp` accepts.
  const executable = { command, args: ['lsp'], transport: TransportKind.stdio };
  const serverOptions = { run: executable, debug: executable };
  const clientOptions = {
    documentSelector: [
      { scheme: 'file', language: 'rsl' },
      { scheme: 'untitled', language: 'rsl' },
    ],
    initializationOptions: initializationOptions(),
    // Sends `workspace/didChangeConfiguration` with `{ relit: … }` when a `relit.*` setting changes.
    synchronize: {
      configurationSection: 'relit',
      // Headers and relit.toml edited outside the editor reach the server (workspace/didChangeWatchedFiles).
      fileEvents: vscode.workspace.createFileSystemWatcher('**/{*.h,*.sl,relit.toml}'),
    },
    outputChannelName: 'relit',
  };
  client = new LanguageClient('relit', 'relit', serverOptions, clientOptions);

  const profile = vscode.window.createStatusBarItem(vscode.StatusBarAlignment.Left, 0);
  context.subscriptions.push(profile);
  context.subscriptions.push(
    vscode.workspace.onDidChangeConfiguration((event) => {
      if (event.affectsConfiguration('relit.serverPath')) {
        vscode.window.showInformationMessage('relit: reload the window to start the server at the new path.');
      }
    }),
  );

  try {
    await client.start();
  } catch (error) {
    vscode.window.showErrorMessage(
      `relit: cannot start \`${command} lsp\` (${error && error.message ? error.message : error}). ` +
        'Install relit (`cargo install --path .` in the relit checkout) or set `relit.serverPath`.',
    );
    return;
  }
  // The server's commands (`relit.toggleEditable`, run by the code lenses) are registered by the client itself.
  context.subscriptions.push(client.onNotification('relit/profile', (report) => showProfile(profile, report)));
}

function deactivate() {
  return client ? client.stop() : undefined;
}

module.exports = { activate, deactivate };
