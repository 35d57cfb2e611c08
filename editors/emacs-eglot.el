;; tierlint's language server in Emacs with eglot (built in since Emacs 29):
;; add to init.el (`tierlint' on PATH), then M-x eglot in a shader buffer.
;; Needs a GLSL mode (glsl-mode from MELPA, or any mode bound to the files).
(with-eval-after-load 'eglot
  (add-to-list 'eglot-server-programs
               ;; Optional :initializationOptions: the GPUs to show (else the
               ;; .tierlint.json found upward chooses).
               '(glsl-mode . ("tierlint" "lsp" :initializationOptions
                              (:gpus ["mali-400-mp" "g6x30"])))))
(add-hook 'glsl-mode-hook #'eglot-ensure)
